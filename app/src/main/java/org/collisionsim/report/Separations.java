package org.collisionsim.report;

import java.util.Locale;

/**
 * How close drones came, three ways: the least 3D distance, and how close the collision volumes came horizontally
 * (of drones within the half-height of each other) and vertically (of drones within the radius). NaN: no such pair
 * (yet), or results older than the figure.
 */
public record Separations(double minM, double horizontalM, double verticalM) {

    public static final Separations NONE = new Separations(Double.NaN, Double.NaN, Double.NaN);

    /** The least of each figure over both (NaN ignored). */
    public Separations least(Separations o) {
        return new Separations(least(minM, o.minM), least(horizontalM, o.horizontalM), least(verticalM, o.verticalM));
    }

    /** "12.3 m (h 5.1 m, v n/a)": a table cell, a status bar. */
    public String brief() {
        return metres(minM) + " (h " + metres(horizontalM) + ", v " + metres(verticalM) + ")";
    }

    public static String metres(double m) {
        return Double.isNaN(m) ? "n/a" : String.format(Locale.ROOT, "%.1f m", m);
    }

    private static double least(double a, double b) {
        return Double.isNaN(a) ? b : Double.isNaN(b) ? a : Math.min(a, b);
    }
}
