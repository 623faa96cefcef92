package org.collisionsim.mavlink;

/** ArduCopter flight modes (HEARTBEAT.custom_mode). */
public enum CopterMode {
    STABILIZE(0), ACRO(1), ALT_HOLD(2), AUTO(3), GUIDED(4), LOITER(5), RTL(6), CIRCLE(7), LAND(9),
    DRIFT(11), SPORT(13), FLIP(14), AUTOTUNE(15), POSHOLD(16), BRAKE(17), THROW(18), AVOID_ADSB(19),
    GUIDED_NOGPS(20), SMART_RTL(21), UNKNOWN(-1);

    private final int customMode;

    CopterMode(int customMode) {
        this.customMode = customMode;
    }

    public int customMode() {
        return customMode;
    }

    public static CopterMode of(long customMode) {
        for (CopterMode m : values()) {
            if (m.customMode == customMode) {
                return m;
            }
        }
        return UNKNOWN;
    }
}
