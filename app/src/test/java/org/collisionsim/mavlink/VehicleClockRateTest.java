package org.collisionsim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class VehicleClockRateTest {

    private static final long SECOND = 1_000_000_000L;

    @Test
    void unknownUntilTenSimulatedSeconds() {
        VehicleClockRate r = new VehicleClockRate();
        assertThat(r.rate()).isNaN();
        r.sample(5_000, 0);
        r.sample(14_000, 9 * SECOND);
        assertThat(r.rate()).isNaN();
    }

    @Test
    void aVehicleInStepIsOne() {
        VehicleClockRate r = new VehicleClockRate();
        r.sample(40_000, 3 * SECOND);
        r.sample(240_000, 203 * SECOND);
        assertThat(r.rate()).isCloseTo(1.0, within(1e-9));
    }

    @Test
    void aStarvedVehicleIsBelowOne() {
        // speed-up 10 asked, 6.2 delivered: 100 simulated seconds are 62 on the vehicle
        VehicleClockRate r = new VehicleClockRate();
        r.sample(1_000, 0);
        r.sample(63_000, 100 * SECOND);
        assertThat(r.rate()).isCloseTo(0.62, within(1e-9));
    }

    @Test
    void aRebootStartsOver() {
        VehicleClockRate r = new VehicleClockRate();
        r.sample(100_000, 0);
        r.sample(150_000, 100 * SECOND);
        r.sample(500, 101 * SECOND);
        r.sample(20_500, 121 * SECOND);
        assertThat(r.rate()).isCloseTo(1.0, within(1e-9));
    }
}
