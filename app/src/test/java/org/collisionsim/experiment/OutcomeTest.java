package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** How a run ended, and the exit code each outcome gives. */
class OutcomeTest {

    @Test
    void aCollisionWithAvoidanceIsACollisionEvenWhenOnlyRecorded() {
        // --protocol on --collisions record: the protocol failed, exit 3
        assertThat(Outcome.of(false, false, true, true)).isEqualTo(Outcome.COLLISION);
        assertThat(Outcome.COLLISION.exitCode()).isEqualTo(3);
    }

    @Test
    void aRecordedCollisionWithoutAvoidanceCompletes() {
        assertThat(Outcome.of(false, false, true, false)).isEqualTo(Outcome.COMPLETED);
        assertThat(Outcome.of(false, false, false, true)).isEqualTo(Outcome.COMPLETED);
    }

    @Test
    void interruptionAndAbortComeBeforeCollisions() {
        assertThat(Outcome.of(true, true, true, true)).isEqualTo(Outcome.INTERRUPTED);
        assertThat(Outcome.of(false, true, true, true)).isEqualTo(Outcome.ABORTED);
        assertThat(Outcome.INTERRUPTED.exitCode()).isEqualTo(130);
        assertThat(Outcome.INTERRUPTED.label()).isEqualTo("interrupted");
    }
}
