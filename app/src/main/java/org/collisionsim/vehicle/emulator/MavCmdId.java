package org.collisionsim.vehicle.emulator;

/**
 * The MAV_CMD numbers the emulated firmware acts on, as ints because mission items and COMMAND_LONG carry them as
 * numbers that need not be known to the MAVLink library. The emulator's own table, kept apart from the controller's
 * so that a wrong number on one side is caught by the other.
 */
final class MavCmdId {

    static final int NAV_WAYPOINT = 16;
    static final int NAV_LOITER_UNLIM = 17;
    static final int NAV_LOITER_TIME = 19;
    static final int NAV_RETURN_TO_LAUNCH = 20;
    static final int NAV_LAND = 21;
    static final int NAV_TAKEOFF = 22;
    static final int NAV_SPLINE_WAYPOINT = 82;
    static final int DO_SET_MODE = 176;
    static final int DO_CHANGE_SPEED = 178;
    static final int MISSION_START = 300;
    static final int COMPONENT_ARM_DISARM = 400;

    private MavCmdId() {
    }
}
