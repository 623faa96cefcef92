package org.collisionsim.vehicle.emulator;

import org.collisionsim.api.GeoPoint;
import org.collisionsim.geo.Geodesy;

/**
 * The flat local frame the physics runs in: east, north, up metres around home. A flat earth is accurate to far
 * less than a metre over the few kilometres a mission spans, and keeps each physics step a few multiplications.
 *
 * @param home            ground position, altitude above mean sea level
 * @param metresPerDegLat north metres per degree of latitude
 * @param metresPerDegLon east metres per degree of longitude at home's latitude
 */
record LocalFrame(GeoPoint home, double metresPerDegLat, double metresPerDegLon) {

    static LocalFrame around(GeoPoint home) {
        double perDegLat = Math.toRadians(Geodesy.EARTH_RADIUS_M);
        return new LocalFrame(home, perDegLat, perDegLat * Math.cos(Math.toRadians(home.latDeg())));
    }

    GeoPoint toGeo(double eastM, double northM, double upM) {
        return new GeoPoint(home.latDeg() + northM / metresPerDegLat, home.lonDeg() + eastM / metresPerDegLon,
                home.altM() + upM);
    }

    double eastM(double lonDeg) {
        return (lonDeg - home.lonDeg()) * metresPerDegLon;
    }

    double northM(double latDeg) {
        return (latDeg - home.latDeg()) * metresPerDegLat;
    }
}
