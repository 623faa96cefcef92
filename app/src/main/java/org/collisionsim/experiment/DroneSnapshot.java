package org.collisionsim.experiment;

import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.ProtocolView;

/**
 * One drone at one instant, as the engine sees it: immutable, safe to hand to another thread.
 *
 * @param position         latitude/longitude with the altitude relative to home; null before the first report
 * @param mode             flight mode name (HEARTBEAT)
 * @param currentWaypoint  MISSION_CURRENT seq of the uploaded mission (seq 0 is home)
 * @param waypointCount    items of the uploaded mission, home and the appended LAND included
 * @param waypointsReached mission items reached during the test
 * @param landed           it landed (disarmed) after the test started
 * @param protocol         what the protocol shows of it ({@link ProtocolView#NONE} without one)
 */
public record DroneSnapshot(int id, GeoPoint position, double groundSpeedMps, double climbMps, double headingDeg,
                            String mode, boolean armed, int currentWaypoint, int waypointCount, int waypointsReached,
                            boolean landed, ProtocolView protocol) {

    public boolean hasPosition() {
        return position != null;
    }
}
