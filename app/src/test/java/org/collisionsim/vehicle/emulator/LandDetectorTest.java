package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;

import org.collisionsim.vehicle.emulator.LandDetector.OnGround;
import org.junit.jupiter.api.Test;

/** Land detection and auto-disarm of {@link LandDetector}. */
class LandDetectorTest {

    private static final long S = 1_000_000_000L;
    private static final long DELAY = 10 * S;

    /** Steps every 20 ms from the start and returns the seconds until the detector says DISARMS, or -1. */
    private static double secondsToDisarm(LandDetector d, long startNanos, boolean throttleLow, boolean atOnce,
                                          long delayNanos) {
        for (long t = startNanos; t < startNanos + 60 * S; t += 20_000_000L) {
            if (d.step(t, false, throttleLow, atOnce, delayNanos) == OnGround.DISARMS) {
                return (t - startNanos) / 1e9;
            }
        }
        return -1;
    }

    @Test
    void armedWithoutTakingOffDisarmsAfterTheDelay() {
        LandDetector d = new LandDetector();
        d.armed(5 * S);
        assertThat(secondsToDisarm(d, 5 * S, true, false, DELAY)).isEqualTo(10.0);
    }

    @Test
    void afterATouchdownLandDisarmsOnceLandedAndOtherModesAfterTheDelay() {
        LandDetector land = new LandDetector();
        land.touchedDown(0);
        assertThat(secondsToDisarm(land, 0, true, true, DELAY)).isEqualTo(LandDetector.LAND_DETECT_NANOS / 1e9);
        LandDetector loiter = new LandDetector();
        loiter.touchedDown(0);
        assertThat(secondsToDisarm(loiter, 0, true, false, DELAY)).isEqualTo(LandDetector.LAND_DETECT_NANOS / 1e9 + 10);
    }

    @Test
    void anActiveThrottleOrNoDelayKeepsItArmedAndAClimbLiftsOff() {
        LandDetector d = new LandDetector();
        d.armed(0);
        assertThat(secondsToDisarm(d, 0, false, false, DELAY)).as("throttle up").isEqualTo(-1);
        assertThat(secondsToDisarm(d, 60 * S, true, false, 0)).as("DISARM_DELAY 0").isEqualTo(-1);
        assertThat(d.onGround()).isTrue();
        assertThat(d.step(120 * S, true, true, true, DELAY)).isEqualTo(OnGround.LIFTS_OFF);
        assertThat(d.onGround()).isFalse();
    }
}
