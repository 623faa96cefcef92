package org.collisionsim.mavlink;

/**
 * How fast a vehicle's own clock (the boot time it stamps on its telemetry) runs against the simulation clock.
 * A SITL process asked for speed-up S that the CPU cannot sustain runs slower than S times wall time, while the
 * simulation clock assumes exactly S: every simulated time reported is then too long by 1 / rate.
 */
final class VehicleClockRate {

    /** Below this much simulated time between samples the rate is mostly message jitter. */
    private static final long MIN_SPAN_NANOS = 10_000_000_000L;

    private long firstBootMs = -1;
    private long firstNanos;
    private long lastBootMs;
    private long lastNanos;

    /** @param bootMs the vehicle's time since boot, @param nanos the simulation clock when it arrived */
    void sample(long bootMs, long nanos) {
        if (firstBootMs < 0 || bootMs < lastBootMs) { // first sample, or the vehicle rebooted
            firstBootMs = bootMs;
            firstNanos = nanos;
        }
        lastBootMs = bootMs;
        lastNanos = nanos;
    }

    /** Vehicle seconds per simulated second since the first sample, or NaN until enough time has passed. */
    double rate() {
        long spanNanos = lastNanos - firstNanos;
        if (firstBootMs < 0 || spanNanos < MIN_SPAN_NANOS) {
            return Double.NaN;
        }
        return (lastBootMs - firstBootMs) * 1e6 / spanNanos;
    }
}
