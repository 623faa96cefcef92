package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import io.dronefleet.mavlink.common.RcChannelsOverride;
import org.junit.jupiter.api.Test;

/** The throttle stick of {@link RcThrottle}: override, its timeout, and the climb rate it asks for. */
class RcThrottleTest {

    private static final long MS = 1_000_000L;

    private final RcThrottle throttle = new RcThrottle(new CopterParameters(1, new Outbox()));

    private void override(int pwm, long nowNanos) {
        throttle.onOverride(RcChannelsOverride.builder().targetSystem(1).chan3Raw(pwm).build(), nowNanos);
    }

    @Test
    void anOverrideHoldsForUnderASecondThenTheStickIsAtTheBottom() {
        assertThat(throttle.pwm(0)).isEqualTo(1000);
        override(1500, 0);
        assertThat(throttle.pwm(999 * MS)).isEqualTo(1500);
        assertThat(throttle.low(999 * MS)).isFalse();
        assertThat(throttle.pwm(1000 * MS)).isEqualTo(1000);
        assertThat(throttle.low(1000 * MS)).isTrue();
    }

    @Test
    void zeroReleasesTheChannelAndUint16MaxLeavesItAsItWas() {
        override(1700, 0);
        override(0xFFFF, 500 * MS);
        assertThat(throttle.pwm(900 * MS)).isEqualTo(1700);
        assertThat(throttle.pwm(1200 * MS)).as("UINT16_MAX did not renew the override").isEqualTo(1000);
        override(1700, 2000 * MS);
        override(0, 2100 * MS);
        assertThat(throttle.pwm(2200 * MS)).isEqualTo(1000);
    }

    @Test
    void midStickHoldsAndFullStickClimbsOrDescendsAtPilotVelZMax() {
        override(1500, 0);
        assertThat(throttle.climbRateMps(0)).isZero();
        override(1600, 0);
        assertThat(throttle.climbRateMps(0)).as("edge of THR_DZ").isZero();
        override(2000, 0);
        assertThat(throttle.climbRateMps(0)).isCloseTo(2.5, within(1e-9));
        override(1750, 0);
        assertThat(throttle.climbRateMps(0)).isCloseTo(2.5 * 150 / 400, within(1e-9));
        assertThat(throttle.climbRateMps(5000 * MS)).as("no override: bottom").isCloseTo(-2.5, within(1e-9));
    }
}
