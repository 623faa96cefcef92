package org.collisionsim.api;


/**
 * A drone's latest telemetry, immutable.
 *
 * @param positionNanos   simulation time the position was reported
 * @param climbMps        vertical speed, positive up
 * @param position        latitude, longitude and altitude relative to home; null before the first fix
 * @param utm             the same in the run's UTM projection; null before the first fix
 * @param headingDeg      0 north, clockwise
 * @param mode            flight mode name (STABILIZE, GUIDED, AUTO, LOITER, LAND, ...)
 * @param currentWaypoint seq of the mission item it flies to (see {@link DroneContext#mission()})
 */
public record OwnState(long positionNanos, GeoPoint position, UtmPoint utm, double groundSpeedMps,
                       double climbMps, double headingDeg, String mode, boolean armed, int currentWaypoint) {

    public boolean hasPosition() {
        return position != null;
    }
}
