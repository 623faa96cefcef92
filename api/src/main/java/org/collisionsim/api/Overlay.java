package org.collisionsim.api;

import java.util.List;

/**
 * Something a protocol wants drawn on the map for one drone: the engine knows nothing of what it means, the desktop
 * draws it in the map's own projection.
 *
 * @param kind    how to draw it
 * @param label   what it is, for the legend and tooltips (e.g. "predicted route of drone 2", "safe point")
 * @param points  WGS84 points, altitude relative to home
 * @param radiusM the radius of the circles ({@link Kind#BAND}, {@link Kind#CIRCLE}); 0 for the others
 */
public record Overlay(Kind kind, String label, List<GeoPoint> points, double radiusM) {

    public enum Kind {
        /** A circle of radiusM around every point: a predicted route seen as a band. */
        BAND,
        /** One circle of radiusM around the first point (e.g. a risk distance around the drone). */
        CIRCLE,
        /** A marker on every point (e.g. a safe point, a move-aside target). */
        MARKER,
        /** A polyline through the points. */
        LINE
    }

    public Overlay {
        points = List.copyOf(points);
        if (!(radiusM >= 0)) {
            throw new IllegalArgumentException("radiusM must be >= 0: " + radiusM);
        }
    }
}
