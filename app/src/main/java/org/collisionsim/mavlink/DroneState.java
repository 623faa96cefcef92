package org.collisionsim.mavlink;

import org.collisionsim.api.GeoPoint;

/**
 * An immutable telemetry snapshot of one drone, as last reported over MAVLink.
 *
 * @param position        GLOBAL_POSITION_INT latitude/longitude, altitude above mean sea level
 * @param relativeAltM    altitude above home
 * @param velocityNorthMps velocity north
 * @param velocityEastMps velocity east
 * @param velocityDownMps velocity down (positive when descending)
 * @param headingDeg      heading 0..360
 * @param mode            flight mode from HEARTBEAT
 * @param armed           from HEARTBEAT base_mode
 * @param gpsReady        EKF reports an absolute horizontal position and is not in constant-position mode
 * @param currentWaypoint MISSION_CURRENT seq
 * @param lastReachedWaypoint last MISSION_ITEM_REACHED seq, or -1
 * @param positionNanos   simulated time of the last position update, or -1 when none yet
 */
public record DroneState(GeoPoint position, double relativeAltM, double velocityNorthMps, double velocityEastMps,
                         double velocityDownMps, double headingDeg, CopterMode mode, boolean armed, boolean gpsReady,
                         int currentWaypoint, int lastReachedWaypoint, long positionNanos) {

    public double groundSpeedMps() {
        return Math.hypot(velocityNorthMps, velocityEastMps);
    }

    /** The position with its altitude above home, as protocols, the map and the collision check use it. */
    public GeoPoint relativePosition() {
        return position.withAltM(relativeAltM);
    }

    public boolean hasPosition() {
        return positionNanos >= 0;
    }
}
