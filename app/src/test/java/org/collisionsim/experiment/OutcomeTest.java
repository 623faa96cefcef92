package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** How a run ended, and the exit code each outcome gives. */
class OutcomeTest {

    @Test
    void aCollisionWithAvoidanceIsACollisionEvenWhenOnlyRecorded() {
        // --protocol on --collisions record: the protocol failed, exit 3
        assertThat(Outcome.of(false, false, true, true, false)).isEqualTo(Outcome.COLLISION);
        assertThat(Outcome.COLLISION.exitCode()).isEqualTo(3);
    }

    @Test
    void aRecordedCollisionWithoutAvoidanceCompletes() {
        assertThat(Outcome.of(false, false, true, false, false)).isEqualTo(Outcome.COMPLETED);
        assertThat(Outcome.of(false, false, false, true, false)).isEqualTo(Outcome.COMPLETED);
    }

    @Test
    void interruptionAndAbortComeBeforeCollisions() {
        assertThat(Outcome.of(true, true, true, true, false)).isEqualTo(Outcome.INTERRUPTED);
        assertThat(Outcome.of(false, true, true, true, false)).isEqualTo(Outcome.ABORTED);
        assertThat(Outcome.INTERRUPTED.exitCode()).isEqualTo(130);
        assertThat(Outcome.INTERRUPTED.label()).isEqualTo("interrupted");
    }

    /** The drone flew on without its protocol: the run completes, but not cleanly; anything worse comes first. */
    @Test
    void aProtocolFailureCompletesWithFailureUnlessSomethingWorseHappened() {
        assertThat(Outcome.of(false, false, false, true, true)).isEqualTo(Outcome.COMPLETED_WITH_FAILURE);
        assertThat(Outcome.of(false, false, true, false, true)).isEqualTo(Outcome.COMPLETED_WITH_FAILURE);
        assertThat(Outcome.of(false, false, true, true, true)).isEqualTo(Outcome.COLLISION);
        assertThat(Outcome.of(false, true, false, true, true)).isEqualTo(Outcome.ABORTED);
        assertThat(Outcome.COMPLETED_WITH_FAILURE.exitCode()).isEqualTo(5);
        assertThat(Outcome.COMPLETED_WITH_FAILURE.label()).isEqualTo("completed-with-failure");
    }
}
