package org.collisionsim.protocol.thesis;

/** The six states of the collision avoidance protocol (SPEC §8); the code is what a beacon's mode carries. */
public enum ProtocolState {
    NORMAL(0), STAND_STILL(1), MOVING_ASIDE(2), GO_ON_PLEASE(3), PASSING_BY(4), EMERGENCY_LAND(5);

    private final short code;

    ProtocolState(int code) {
        this.code = (short) code;
    }

    public short code() {
        return code;
    }

    /** The state of a beacon's mode field; unknown codes are rejected by the codec before this. */
    public static ProtocolState ofCode(int code) {
        for (ProtocolState s : values()) {
            if (s.code == code) {
                return s;
            }
        }
        throw new IllegalArgumentException("unknown protocol state code " + code);
    }
}
