package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.common.MavParamType;
import io.dronefleet.mavlink.common.ParamRequestRead;
import io.dronefleet.mavlink.common.ParamSet;
import io.dronefleet.mavlink.common.ParamValue;

/**
 * The parameter store (ArduPilot's AP_Param) and its PARAM_* protocol. Values are kept as ArduCopter stores them
 * (cm/s, cm, cm/s²), so that PARAM_VALUE reads back what was set; {@link #si} converts, so the physics never sees
 * centimetres.
 */
final class CopterParameters {

    private static final long SECOND_NANOS = 1_000_000_000L;

    private final float[] values = new float[CopterParam.values().length];
    private final Outbox outbox;

    CopterParameters(int systemId, Outbox outbox) {
        this.outbox = outbox;
        for (CopterParam p : CopterParam.values()) {
            values[p.ordinal()] = p.defaultValue();
        }
        values[CopterParam.SYSID_THISMAV.ordinal()] = systemId;
    }

    float get(CopterParam p) {
        return values[p.ordinal()];
    }

    /** By ArduCopter name, or NaN if the emulator does not know it. */
    float get(String name) {
        CopterParam p = CopterParam.byName(name);
        return p == null ? Float.NaN : get(p);
    }

    /** DO_CHANGE_SPEED: in 3.5 the speed setter writes the WPNAV_SPEED variable itself, so a read-back shows it. */
    void setMissionSpeed(float speedMps) {
        if (speedMps > 0) {
            values[CopterParam.WPNAV_SPEED.ordinal()] = speedMps * 100;
        }
    }

    /**
     * A parameter that ArduCopter keeps in centimetres (cm, cm/s, cm/s²) in metres, m/s, m/s²; what the physics
     * works in. The parameter's unit is on its {@link CopterParam} constant.
     */
    double si(CopterParam p) {
        if (!p.centi()) {
            throw new IllegalArgumentException(p + " is not kept in centimetres");
        }
        return get(p) / 100.0;
    }

    /** 3.5 slows toward a stop at twice WPNAV_ACCEL (its slow-down distance v²/4a). */
    double stopDecelMps2() {
        return 2 * si(CopterParam.WPNAV_ACCEL);
    }

    long disarmDelayNanos() {
        return (long) (get(CopterParam.DISARM_DELAY) * SECOND_NANOS);
    }

    /** PARAM_SET: stored (integer types rounded, as AP_Param does) and echoed; unknown names are ignored. */
    void onSet(ParamSet p) {
        CopterParam cp = CopterParam.byName(p.paramId());
        if (cp == null) {
            return;
        }
        float v = p.paramValue();
        values[cp.ordinal()] = cp.type() == MavParamType.MAV_PARAM_TYPE_REAL32 ? v : Math.round(v);
        send(cp);
    }

    /** PARAM_REQUEST_READ by index when the index is valid, else by name. */
    void onRequestRead(ParamRequestRead p) {
        CopterParam cp = p.paramIndex() >= 0 && p.paramIndex() < CopterParam.values().length
                ? CopterParam.values()[p.paramIndex()] : CopterParam.byName(p.paramId());
        if (cp != null) {
            send(cp);
        }
    }

    /** PARAM_REQUEST_LIST: every parameter, in index order. */
    void onRequestList() {
        for (CopterParam cp : CopterParam.values()) {
            send(cp);
        }
    }

    private void send(CopterParam cp) {
        outbox.send(ParamValue.builder().paramId(cp.name()).paramValue(get(cp)).paramType(cp.type())
                .paramCount(CopterParam.values().length).paramIndex(cp.ordinal()).build());
    }
}
