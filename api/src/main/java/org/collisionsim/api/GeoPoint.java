package org.collisionsim.api;

/** A WGS84 position: latitude and longitude in degrees, altitude in metres (its reference is the user's). */
public record GeoPoint(double latDeg, double lonDeg, double altM) {

    public GeoPoint {
        if (!(latDeg >= -90 && latDeg <= 90)) {
            throw new IllegalArgumentException("latitude outside [-90, 90]: " + latDeg);
        }
        if (!(lonDeg >= -180 && lonDeg <= 180)) {
            throw new IllegalArgumentException("longitude outside [-180, 180]: " + lonDeg);
        }
        if (!Double.isFinite(altM)) {
            throw new IllegalArgumentException("altitude is not a number: " + altM);
        }
    }

    public GeoPoint withAltM(double newAltM) {
        return new GeoPoint(latDeg, lonDeg, newAltM);
    }

    @Override
    public String toString() {
        return String.format(java.util.Locale.ROOT, "(%.7f, %.7f, %.1f m)", latDeg, lonDeg, altM);
    }
}
