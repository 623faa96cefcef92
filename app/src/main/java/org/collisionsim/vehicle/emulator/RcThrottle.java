package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.common.RcChannelsOverride;

/**
 * The throttle stick as ArduCopter reads it: an RC_CHANNELS_OVERRIDE of channel 3 while it is repeated, else SITL's
 * own RC input, whose throttle rests at the bottom. The stick sets the climb rate in the pilot-controlled modes and
 * keeps a landed copter from auto-disarming while it is up.
 */
final class RcThrottle {

    /** ArduCopter drops an RC override that is not repeated within about a second. */
    static final long OVERRIDE_TIMEOUT_NANOS = 1_000_000_000L;
    static final int MIN_PWM = 1000;
    static final int MAX_PWM = 2000;
    /** At or below this the throttle counts as "zero" for the auto-disarm. */
    static final int ZERO_PWM = 1100;
    /** RC_CHANNELS_OVERRIDE: 0 hands the channel back to the radio, UINT16_MAX leaves it as it was. */
    private static final int RELEASE = 0;
    private static final int UNCHANGED = 0xFFFF;

    private final CopterParameters params;
    private int overridePwm;
    private long overrideNanos = Long.MIN_VALUE / 2;

    RcThrottle(CopterParameters params) {
        this.params = params;
    }

    void onOverride(RcChannelsOverride rc, long nowNanos) {
        int pwm = rc.chan3Raw();
        if (pwm == RELEASE) {
            overrideNanos = Long.MIN_VALUE / 2;
        } else if (pwm != UNCHANGED) {
            overridePwm = pwm;
            overrideNanos = nowNanos;
        }
    }

    int pwm(long nowNanos) {
        return nowNanos - overrideNanos < OVERRIDE_TIMEOUT_NANOS ? overridePwm : MIN_PWM;
    }

    boolean low(long nowNanos) {
        return pwm(nowNanos) <= ZERO_PWM;
    }

    /** Climb rate the stick asks for: mid-stick (± THR_DZ) holds, full stick is ± PILOT_VELZ_MAX. */
    double climbRateMps(long nowNanos) {
        int pwm = pwm(nowNanos);
        double dz = params.get(CopterParam.THR_DZ);
        double max = params.si(CopterParam.PILOT_VELZ_MAX);
        double mid = (MIN_PWM + MAX_PWM) / 2.0;
        if (pwm < mid - dz) {
            return -max * Math.min(1, (mid - dz - pwm) / (mid - dz - MIN_PWM));
        }
        if (pwm > mid + dz) {
            return max * Math.min(1, (pwm - mid - dz) / (MAX_PWM - mid - dz));
        }
        return 0;
    }
}
