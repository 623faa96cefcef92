package org.collisionsim.vehicle.emulator;

/**
 * Whether the copter is on the ground, and when an armed copter on the ground disarms (ArduCopter's land detector
 * and auto-disarm): the detector needs {@link #LAND_DETECT_NANOS} on the ground to call it landed; LAND, RTL's
 * landing and a mission's landing then disarm at once, anything else after DISARM_DELAY with the throttle low.
 */
final class LandDetector {

    /**
     * The land detector calls it landed this long after touchdown: 3.5 wants its conditions (throttle at its lower
     * limit, no climb) held for 1 s, and the throttle takes about half a second to wind down once on the ground. SITL
     * disarmed 2.3–2.4 s after its altitude read 0.1 m (0.2 s before touchdown at LAND_SPEED), read from 1 Hz
     * HEARTBEATs (so ±0.5 s), and LAND from a 5 m hover took 12.8 s where the descent alone is some 11 s.
     */
    static final long LAND_DETECT_NANOS = 1_500_000_000L;

    /** What an armed copter on the ground does in one step. */
    enum OnGround { LIFTS_OFF, WAITS, DISARMS }

    private boolean onGround = true;
    private long touchdownNanos;
    private long throttleActiveNanos;

    boolean onGround() {
        return onGround;
    }

    /** Arming on the ground counts as landed already: an armed copter that never takes off disarms on schedule. */
    void armed(long nowNanos) {
        onGround = true;
        touchdownNanos = nowNanos - LAND_DETECT_NANOS;
        throttleActiveNanos = nowNanos;
    }

    void touchedDown(long nowNanos) {
        onGround = true;
        touchdownNanos = nowNanos;
    }

    /**
     * One step of an armed copter on the ground.
     *
     * @param liftOffWanted     whether the position controller asks to climb
     * @param throttleLow       whether the throttle stick is at zero
     * @param disarmWhenLanded  whether the mode disarms as soon as it has landed (LAND, RTL's landing)
     * @param disarmDelayNanos  DISARM_DELAY (0: never by itself)
     */
    OnGround step(long nowNanos, boolean liftOffWanted, boolean throttleLow, boolean disarmWhenLanded,
                  long disarmDelayNanos) {
        if (liftOffWanted) {
            onGround = false;
            return OnGround.LIFTS_OFF;
        }
        if (!throttleLow) {
            throttleActiveNanos = nowNanos;
        }
        long landedNanos = touchdownNanos + LAND_DETECT_NANOS;
        if (nowNanos < landedNanos) {
            return OnGround.WAITS;
        }
        if (disarmWhenLanded) {
            return OnGround.DISARMS;
        }
        boolean delayOver = nowNanos - Math.max(throttleActiveNanos, landedNanos) >= disarmDelayNanos;
        return disarmDelayNanos > 0 && delayOver ? OnGround.DISARMS : OnGround.WAITS;
    }
}
