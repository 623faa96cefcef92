package org.collisionsim.mavlink;

/** The one place where MAVLink result codes become {@link CommandResult}s. */
final class MavResults {

    static final int MAV_RESULT_ACCEPTED = 0;
    static final int MAV_RESULT_TEMPORARILY_REJECTED = 1;
    static final int MAV_RESULT_UNSUPPORTED = 3;
    static final int MAV_RESULT_IN_PROGRESS = 5;

    private MavResults() {
    }

    /** COMMAND_ACK.result (MAV_RESULT). IN_PROGRESS is not final and is handled by the caller. */
    static CommandResult fromMavResult(int mavResult) {
        return switch (mavResult) {
            case 0 -> CommandResult.OK;
            case 1, 2 -> CommandResult.DENIED;
            case 3 -> CommandResult.UNSUPPORTED;
            default -> CommandResult.FAILED;
        };
    }

    /** MISSION_ACK.type (MAV_MISSION_RESULT). */
    static CommandResult fromMissionResult(int missionResult) {
        return switch (missionResult) {
            case 0 -> CommandResult.OK;
            case 2, 3 -> CommandResult.UNSUPPORTED;
            case 15 -> CommandResult.DENIED;
            default -> CommandResult.FAILED;
        };
    }
}
