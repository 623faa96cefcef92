package org.collisionsim.mission;

import org.collisionsim.api.GeoPoint;

/**
 * One MAVLink mission item as it is uploaded (without its sequence number): MAV_CMD, MAV_FRAME, the four
 * command parameters, position (altitude relative to home for {@link #FRAME_GLOBAL_RELATIVE_ALT}) and
 * autocontinue.
 */
public record MissionItem(int command, int frame, float param1, float param2, float param3, float param4,
                          double latDeg, double lonDeg, double altM, boolean autocontinue) {

    public static final int CMD_NAV_WAYPOINT = 16;
    public static final int CMD_NAV_LOITER_TIME = 19;
    public static final int CMD_NAV_RETURN_TO_LAUNCH = 20;
    public static final int CMD_NAV_LAND = 21;
    public static final int CMD_NAV_TAKEOFF = 22;
    public static final int CMD_DO_CHANGE_SPEED = 178;

    public static final int FRAME_GLOBAL = 0;
    public static final int FRAME_MISSION = 2;
    public static final int FRAME_GLOBAL_RELATIVE_ALT = 3;

    /** A plain waypoint at a position, altitude relative to home. */
    public static MissionItem waypoint(GeoPoint p) {
        return new MissionItem(CMD_NAV_WAYPOINT, FRAME_GLOBAL_RELATIVE_ALT, 0, 0, 0, 0,
                p.latDeg(), p.lonDeg(), p.altM(), true);
    }

    /** LAND where the drone is (latitude and longitude 0 mean "here" to ArduCopter). */
    public static MissionItem landHere() {
        return new MissionItem(CMD_NAV_LAND, FRAME_GLOBAL_RELATIVE_ALT, 0, 0, 0, 0, 0, 0, 0, true);
    }

    /**
     * Whether this command flies to its own latitude/longitude (NAV_WAYPOINT and friends with a position).
     * Latitude and longitude both 0 mean "where the drone is" to ArduCopter for every one of them (QGroundControl
     * writes TAKEOFF that way), so such an item is not a point of the path.
     */
    public boolean isPositional() {
        boolean nav = command == CMD_NAV_WAYPOINT || command == CMD_NAV_LOITER_TIME || command == CMD_NAV_TAKEOFF
                || command == CMD_NAV_LAND;
        return nav && (latDeg != 0 || lonDeg != 0);
    }

    public GeoPoint position() {
        return new GeoPoint(latDeg, lonDeg, altM);
    }

    public MissionItem withAltM(double newAltM) {
        return new MissionItem(command, frame, param1, param2, param3, param4, latDeg, lonDeg, newAltM, autocontinue);
    }
}
