package org.collisionsim.cli;

import org.collisionsim.api.InputException;

/**
 * The range of every numeric command-line option, in one place: a value outside it is one line naming the option
 * (exit 2) before anything starts, never a failure later in the run.
 */
final class OptionRanges {

    /** Beyond this the emulator's physics steps and the controller's timers no longer keep up. */
    static final double MAX_SPEEDUP = 1000;
    /** Metres: far above any multicopter's ceiling, so only a typo is refused. */
    static final double MAX_ALTITUDE_M = 10_000;
    /** Seconds: one day. */
    static final double MAX_DURATION_S = 86_400;
    /** Metres: the side of a square a benchmark flies over. */
    static final double MAX_AREA_M = 1_000_000;

    private OptionRanges() {
    }

    /** A number in {@code (0, max]}. */
    static double positive(String option, double value, double max) throws InputException {
        if (!(value > 0 && value <= max)) {
            throw new InputException(option + ": must be a number in (0, " + plain(max) + "], got " + plain(value));
        }
        return value;
    }

    /** A number in {@code [0, max]}. */
    static double nonNegative(String option, double value, double max) throws InputException {
        if (!(value >= 0 && value <= max)) {
            throw new InputException(option + ": must be a number in [0, " + plain(max) + "], got " + plain(value));
        }
        return value;
    }

    /** A whole number in {@code [min, max]}. */
    static int count(String option, int value, int min, int max) throws InputException {
        if (value < min || value > max) {
            throw new InputException(option + ": must be in [" + min + ", " + max + "], got " + value);
        }
        return value;
    }

    private static String plain(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v) : Double.toString(v);
    }
}
