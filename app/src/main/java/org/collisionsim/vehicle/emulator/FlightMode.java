package org.collisionsim.vehicle.emulator;

import java.util.Optional;

/**
 * ArduCopter 3.5's flight modes with their HEARTBEAT.custom_mode numbers. The emulator's own table, kept apart from
 * the controller's so that a wrong number on one side is caught by the other.
 */
enum FlightMode {
    STABILIZE(0), ACRO(1), ALT_HOLD(2), AUTO(3), GUIDED(4), LOITER(5), RTL(6), CIRCLE(7), LAND(9), DRIFT(11),
    SPORT(13), FLIP(14), AUTOTUNE(15), POSHOLD(16), BRAKE(17), THROW(18), AVOID_ADSB(19), GUIDED_NOGPS(20),
    SMART_RTL(21);

    /** base_mode bit that says custom_mode carries the mode (SET_MODE, DO_SET_MODE, HEARTBEAT). */
    static final int CUSTOM_MODE_ENABLED = 1;

    private final int customMode;

    FlightMode(int customMode) {
        this.customMode = customMode;
    }

    int customMode() {
        return customMode;
    }

    static Optional<FlightMode> of(long customMode) {
        for (FlightMode m : values()) {
            if (m.customMode == customMode) {
                return Optional.of(m);
            }
        }
        return Optional.empty();
    }

    /** Modes that hold or fly to a position and so need the EKF's absolute position to be entered. */
    boolean needsPosition() {
        return switch (this) {
            case GUIDED, LOITER, AUTO, RTL, BRAKE, POSHOLD -> true;
            default -> false;
        };
    }

    /** Modes ArduCopter 3.5 arms in; the others refuse with "Arm: Mode not armable". */
    boolean armable() {
        return switch (this) {
            case STABILIZE, ALT_HOLD, LOITER, GUIDED, POSHOLD, ACRO, SPORT, DRIFT -> true;
            default -> false;
        };
    }

    /** Modes HEARTBEAT flags with MAV_MODE_FLAG_GUIDED_ENABLED. */
    boolean guided() {
        return this == GUIDED || this == AUTO || this == RTL;
    }
}
