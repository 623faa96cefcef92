package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.common.MavParamType;

/** The ArduCopter 3.5 parameters the emulator knows, with their SITL defaults and units. */
enum CopterParam {
    SYSID_THISMAV(1, MavParamType.MAV_PARAM_TYPE_INT16, false),
    /** Horizontal mission / guided speed, cm/s. */
    WPNAV_SPEED(500, MavParamType.MAV_PARAM_TYPE_REAL32, true),
    /** Climb speed of missions and guided flight, cm/s. */
    WPNAV_SPEED_UP(250, MavParamType.MAV_PARAM_TYPE_REAL32, true),
    /** Descent speed of missions and guided flight, and LAND's above LAND_ALT_LOW, cm/s. */
    WPNAV_SPEED_DN(150, MavParamType.MAV_PARAM_TYPE_REAL32, true),
    /** Horizontal acceleration of the waypoint target, cm/s²; it slows toward a stop at twice this rate. */
    WPNAV_ACCEL(100, MavParamType.MAV_PARAM_TYPE_REAL32, true),
    /** Vertical acceleration of missions and guided flight, cm/s². */
    WPNAV_ACCEL_Z(100, MavParamType.MAV_PARAM_TYPE_REAL32, true),
    /** A mission waypoint is reached within this, cm. */
    WPNAV_RADIUS(200, MavParamType.MAV_PARAM_TYPE_REAL32, true),
    /** Final descent speed below LAND_ALT_LOW, cm/s. */
    LAND_SPEED(50, MavParamType.MAV_PARAM_TYPE_INT16, true),
    /** Altitude where LAND slows to LAND_SPEED, cm. */
    LAND_ALT_LOW(1000, MavParamType.MAV_PARAM_TYPE_INT16, true),
    /** Pilot climb/descent rate at full stick, cm/s. */
    PILOT_VELZ_MAX(250, MavParamType.MAV_PARAM_TYPE_INT16, true),
    /** Vertical acceleration under pilot control and in LAND, cm/s². */
    PILOT_ACCEL_Z(250, MavParamType.MAV_PARAM_TYPE_INT16, true),
    /** Throttle dead zone around mid-stick, PWM µs. */
    THR_DZ(100, MavParamType.MAV_PARAM_TYPE_INT16, false),
    /** Seconds landed with the throttle low before disarming (outside LAND mode). */
    DISARM_DELAY(10, MavParamType.MAV_PARAM_TYPE_INT8, false),
    /** Altitude RTL climbs to before flying home, cm. */
    RTL_ALT(1500, MavParamType.MAV_PARAM_TYPE_INT32, true),
    /** Battery capacity, mAh (reported, not used). */
    BATT_CAPACITY(3300, MavParamType.MAV_PARAM_TYPE_INT32, false);

    private final float defaultValue;
    private final MavParamType type;
    private final boolean centi;

    CopterParam(float defaultValue, MavParamType type, boolean centi) {
        this.defaultValue = defaultValue;
        this.type = type;
        this.centi = centi;
    }

    float defaultValue() {
        return defaultValue;
    }

    MavParamType type() {
        return type;
    }

    /** Whether ArduCopter keeps it in centimetres (cm, cm/s or cm/s²). */
    boolean centi() {
        return centi;
    }

    static CopterParam byName(String name) {
        for (CopterParam p : values()) {
            if (p.name().equals(name)) {
                return p;
            }
        }
        return null;
    }
}
