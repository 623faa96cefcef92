package org.collisionsim.protocol.thesis;

import static org.assertj.core.api.Assertions.assertThat;
import static org.collisionsim.protocol.thesis.Fixtures.utm;
import static org.collisionsim.protocol.thesis.ProtocolState.EMERGENCY_LAND;
import static org.collisionsim.protocol.thesis.ProtocolState.GO_ON_PLEASE;
import static org.collisionsim.protocol.thesis.ProtocolState.MOVING_ASIDE;
import static org.collisionsim.protocol.thesis.ProtocolState.NORMAL;
import static org.collisionsim.protocol.thesis.Transition.T10_PASSED;
import static org.collisionsim.protocol.thesis.Transition.T11_GO_ON_PLEASE_DEADLOCK;
import static org.collisionsim.protocol.thesis.Transition.T12_GO_ON_PLEASE_OTHER_GONE;
import static org.collisionsim.protocol.thesis.Transition.T13_PASS;
import static org.collisionsim.protocol.thesis.Transition.T15_PASSING_TIMEOUT;
import static org.collisionsim.protocol.thesis.Transition.T1_THIRD_DRONE;
import static org.collisionsim.protocol.thesis.Transition.T2_OTHERS_GONE;
import static org.collisionsim.protocol.thesis.Transition.T3_STAND_STILL_DEADLOCK;
import static org.collisionsim.protocol.thesis.Transition.T7_MOVING_ASIDE_DEADLOCK;
import static org.collisionsim.protocol.thesis.Transition.T8_MOVING_ASIDE_OTHER_GONE;

import java.nio.file.Path;
import java.util.List;
import org.collisionsim.protocol.thesis.SwarmSimulation.PointMass;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;

/**
 * Issue 8 in process: several detectors exchanging their real beacons on a manual clock ({@link SwarmSimulation}),
 * for the transitions that need a third drone or a fault (1, 2, 3, 7, 8, 11, 12, 15), the resume race and the
 * shipped swarm scenarios. Drone 1 flies east and drone 2 west on one line, meeting at the origin.
 */
class SwarmProtocolTest {

    private static final double COLLISION_M = SwarmSimulation.CONFIG.collisionDistanceM();

    private final SwarmSimulation sim = new SwarmSimulation();

    private PointMass lowerHeadOn() {
        return sim.add(1, 10, utm(-300, 0), utm(300, 0));
    }

    private PointMass higherHeadOn() {
        return sim.add(2, 10, utm(300, 0), utm(-300, 0));
    }

    @Test
    void t1AThirdDroneMeetingABusyPairWaitsAndT2ResumesOnceItsWayIsClear() {
        lowerHeadOn();
        higherHeadOn();
        PointMass third = sim.add(3, 10, utm(0, -450), utm(0, 300));
        sim.run(600);
        assertThat(third.transitions).as(sim::report).startsWith(T1_THIRD_DRONE).contains(T2_OTHERS_GONE)
                .doesNotContain(T3_STAND_STILL_DEADLOCK);
        assertThat(sim.minDistanceM()).as(sim::report).isGreaterThan(COLLISION_M);
        assertThat(third.finished()).as(sim::report).isTrue();
    }

    @Test
    void t3AndT7AMoveAsideThatNeverTakesEffectLandsBothDronesAtTheDeadlockTimeout() {
        PointMass lower = lowerHeadOn().losing("moveTo");
        PointMass higher = higherHeadOn();
        sim.run(600);
        assertThat(higher.transitions).as(sim::report).endsWith(T3_STAND_STILL_DEADLOCK);
        assertThat(lower.transitions).as(sim::report).endsWith(T7_MOVING_ASIDE_DEADLOCK);
        assertThat(List.of(lower.detector.state(), higher.detector.state())).containsOnly(EMERGENCY_LAND);
        assertThat(sim.seconds()).as("G_timeout counts from the state's start").isGreaterThan(120);
    }

    @Test
    void t8TheHigherDroneFallingSilentWhileTheLowerMovesAsideLetsItResume() {
        PointMass lower = lowerHeadOn().losing("moveTo");
        PointMass higher = higherHeadOn();
        sim.runUntil(120, () -> lower.detector.state() == MOVING_ASIDE);
        higher.silence();
        sim.runUntil(30, () -> lower.detector.state() != MOVING_ASIDE);
        assertThat(lower.transitions).as(sim::report).endsWith(T8_MOVING_ASIDE_OTHER_GONE);
        assertThat(lower.detector.state()).isEqualTo(NORMAL);
    }

    @Test
    void t11AndT15APassThatNeverTakesEffectLandsTheLowerAndReleasesTheHigher() {
        PointMass lower = lowerHeadOn();
        PointMass higher = higherHeadOn().losing("resume");
        sim.run(600);
        assertThat(higher.transitions).as(sim::report).contains(T13_PASS).endsWith(T15_PASSING_TIMEOUT);
        assertThat(lower.transitions).as(sim::report).endsWith(T11_GO_ON_PLEASE_DEADLOCK);
        assertThat(higher.detector.state()).as("the higher drone never lands").isEqualTo(NORMAL);
    }

    @Test
    void t12TheHigherDroneFallingSilentWhileTheLowerYieldsLetsItResume() {
        PointMass lower = lowerHeadOn();
        PointMass higher = higherHeadOn().losing("resume");
        sim.runUntil(120, () -> lower.detector.state() == GO_ON_PLEASE);
        higher.silence();
        sim.runUntil(30, () -> lower.detector.state() != GO_ON_PLEASE);
        assertThat(lower.transitions).as(sim::report).endsWith(T12_GO_ON_PLEASE_OTHER_GONE)
                .doesNotContain(T10_PASSED);
    }

    /**
     * The resume race: 3-head-on-and-crossing collided here (2.2 m) while a drone resumed without looking at the way
     * ahead, and on the emulator 4-compass did (4.98 m).
     */
    @ParameterizedTest
    @ValueSource(strings = {"3-head-on-and-crossing", "3-crossing", "4-compass", "5-random-s4", "6-random-s2"})
    void aShippedSwarmScenarioEndsWithoutCollisionNorEmergencyLanding(String name) throws Exception {
        SwarmSimulation flown = SwarmSimulation.of(Path.of("missions", "multi", name)).run(900);
        assertThat(flown.minDistanceM()).as(flown::report).isGreaterThan(COLLISION_M);
        assertThat(flown.drones()).as(flown::report).allSatisfy(d -> {
            assertThat(d.detector.state()).isEqualTo(NORMAL);
            assertThat(d.finished()).isTrue();
        });
    }
}
