package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.common.MavParamType;

/** The ArduCopter 3.5 parameters the emulator knows, with their SITL defaults and units. */
enum CopterParam {
    SYSID_THISMAV(1, MavParamType.MAV_PARAM_TYPE_INT16),
    /** Horizontal mission / guided speed, cm/s. */
    WPNAV_SPEED(500, MavParamType.MAV_PARAM_TYPE_REAL32),
    WPNAV_SPEED_UP(250, MavParamType.MAV_PARAM_TYPE_REAL32),
    WPNAV_SPEED_DN(150, MavParamType.MAV_PARAM_TYPE_REAL32),
    /** Horizontal acceleration of the waypoint target, cm/s²; it slows toward a stop at twice this rate. */
    WPNAV_ACCEL(100, MavParamType.MAV_PARAM_TYPE_REAL32),
    WPNAV_ACCEL_Z(100, MavParamType.MAV_PARAM_TYPE_REAL32),
    WPNAV_RADIUS(200, MavParamType.MAV_PARAM_TYPE_REAL32),
    /** Final descent speed below LAND_ALT_LOW, cm/s. */
    LAND_SPEED(50, MavParamType.MAV_PARAM_TYPE_INT16),
    LAND_ALT_LOW(1000, MavParamType.MAV_PARAM_TYPE_INT16),
    /** Pilot climb/descent rate at full stick, cm/s. */
    PILOT_VELZ_MAX(250, MavParamType.MAV_PARAM_TYPE_INT16),
    PILOT_ACCEL_Z(250, MavParamType.MAV_PARAM_TYPE_INT16),
    THR_DZ(100, MavParamType.MAV_PARAM_TYPE_INT16),
    /** Seconds landed with the throttle low before disarming (outside LAND mode). */
    DISARM_DELAY(10, MavParamType.MAV_PARAM_TYPE_INT8),
    RTL_ALT(1500, MavParamType.MAV_PARAM_TYPE_INT32),
    BATT_CAPACITY(3300, MavParamType.MAV_PARAM_TYPE_INT32);

    private final float defaultValue;
    private final MavParamType type;

    CopterParam(float defaultValue, MavParamType type) {
        this.defaultValue = defaultValue;
        this.type = type;
    }

    float defaultValue() {
        return defaultValue;
    }

    MavParamType type() {
        return type;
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
