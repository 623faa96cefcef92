package org.collisionsim.protocol.thesis;

import static org.assertj.core.api.Assertions.assertThat;
import static org.collisionsim.protocol.thesis.Fixtures.utm;

import org.collisionsim.api.UtmPoint;
import org.junit.jupiter.api.Test;

class OvertakeTrackerTest {

    private final UtmPoint stopped = utm(0, 8);

    @Test
    void passedOnceTheDistanceGrowsThreeSamplesInARow() {
        OvertakeTracker t = new OvertakeTracker(3);
        for (double x = -50; x <= 0; x += 10) {
            t.observe(utm(x, 0), stopped);
            assertThat(t.hasPassed()).as("approaching at %s", x).isFalse();
        }
        t.observe(utm(10, 0), stopped);
        t.observe(utm(20, 0), stopped);
        assertThat(t.hasPassed()).isFalse();
        t.observe(utm(30, 0), stopped);
        assertThat(t.hasPassed()).isTrue();
    }

    @Test
    void aShrinkingSampleRestartsTheCount() {
        OvertakeTracker t = new OvertakeTracker(3);
        t.observe(utm(10, 0), stopped);
        t.observe(utm(20, 0), stopped);
        t.observe(utm(30, 0), stopped);
        t.observe(utm(25, 0), stopped);
        t.observe(utm(35, 0), stopped);
        assertThat(t.hasPassed()).isFalse();
    }

    @Test
    void aHoveringPasserNeverPasses() {
        OvertakeTracker t = new OvertakeTracker(3);
        for (int i = 0; i < 10; i++) {
            t.observe(utm(-40, 0), stopped);
        }
        assertThat(t.hasPassed()).isFalse();
    }

    @Test
    void resetForgetsEarlierGrowth() {
        OvertakeTracker t = new OvertakeTracker(2);
        t.observe(utm(10, 0), stopped);
        t.observe(utm(20, 0), stopped);
        t.observe(utm(30, 0), stopped);
        assertThat(t.hasPassed()).isTrue();
        t.reset();
        assertThat(t.hasPassed()).isFalse();
    }
}
