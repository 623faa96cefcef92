package org.collisionsim.api;

/** A UTM position in metres within one zone and hemisphere; {@code altM} is carried along unchanged. */
public record UtmPoint(double eastingM, double northingM, double altM, int zone, boolean south) {

    public double horizontalDistanceM(UtmPoint other) {
        return Math.hypot(eastingM - other.eastingM, northingM - other.northingM);
    }

    public double distance3dM(UtmPoint other) {
        double dz = altM - other.altM;
        double h = horizontalDistanceM(other);
        return Math.sqrt(h * h + dz * dz);
    }
}
