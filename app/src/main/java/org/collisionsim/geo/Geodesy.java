package org.collisionsim.geo;

import org.collisionsim.api.GeoPoint;

/** Distances and bearings on the WGS84 sphere approximation (error well under 0.5 % at drone ranges). */
public final class Geodesy {

    /** Mean Earth radius, metres. */
    public static final double EARTH_RADIUS_M = 6_371_008.8;

    private Geodesy() {
    }

    /** Great-circle (haversine) distance between two points, ignoring altitude. */
    public static double horizontalDistanceM(GeoPoint a, GeoPoint b) {
        double lat1 = Math.toRadians(a.latDeg());
        double lat2 = Math.toRadians(b.latDeg());
        double dLat = lat2 - lat1;
        double dLon = Math.toRadians(b.lonDeg() - a.lonDeg());
        double h = Math.sin(dLat / 2) * Math.sin(dLat / 2)
                + Math.cos(lat1) * Math.cos(lat2) * Math.sin(dLon / 2) * Math.sin(dLon / 2);
        return 2 * EARTH_RADIUS_M * Math.asin(Math.min(1, Math.sqrt(h)));
    }

    /** Straight-line distance combining the horizontal distance and the altitude difference. */
    public static double distance3dM(GeoPoint a, GeoPoint b) {
        double h = horizontalDistanceM(a, b);
        double dz = a.altM() - b.altM();
        return Math.sqrt(h * h + dz * dz);
    }

    /** Initial bearing from a to b, degrees clockwise from north in [0, 360). */
    public static double bearingDeg(GeoPoint a, GeoPoint b) {
        double lat1 = Math.toRadians(a.latDeg());
        double lat2 = Math.toRadians(b.latDeg());
        double dLon = Math.toRadians(b.lonDeg() - a.lonDeg());
        double y = Math.sin(dLon) * Math.cos(lat2);
        double x = Math.cos(lat1) * Math.sin(lat2) - Math.sin(lat1) * Math.cos(lat2) * Math.cos(dLon);
        double deg = Math.toDegrees(Math.atan2(y, x));
        return (deg + 360) % 360;
    }
}
