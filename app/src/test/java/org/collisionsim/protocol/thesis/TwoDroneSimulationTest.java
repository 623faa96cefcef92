package org.collisionsim.protocol.thesis;

import static org.assertj.core.api.Assertions.assertThat;
import static org.collisionsim.protocol.thesis.Fixtures.utm;

import java.util.EnumSet;
import java.util.List;
import java.util.Set;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.protocol.thesis.SwarmSimulation.PointMass;
import org.junit.jupiter.api.Test;

/** Two point-mass drones of a {@link SwarmSimulation}, each with its own detector and beacons, on a manual clock. */
class TwoDroneSimulationTest {

    private static final ProtocolConfig CONFIG = SwarmSimulation.CONFIG;

    @Test
    void headOnTheLowerDroneMovesAsideAndTheHigherPassesBy() {
        Result r = simulate(List.of(utm(0, 0), utm(400, 0)), 10, List.of(utm(400, 0), utm(0, 0)), 10);
        assertThat(r.minDistanceM).isGreaterThan(CONFIG.collisionDistanceM());
        assertThat(r.transitions1).contains(Transition.T0_RISK, Transition.T6_MOVE_ASIDE,
                Transition.T9_SAFE_POINT_REACHED, Transition.T10_PASSED);
        assertThat(r.transitions2).contains(Transition.T0_RISK, Transition.T13_PASS, Transition.T14_OVERTAKEN)
                .doesNotContain(Transition.T6_MOVE_ASIDE, Transition.T5_GO_ON_PLEASE);
        assertBothBackToNormalAtTheirGoals(r);
    }

    @Test
    void overtakingTheSlowerLowerDroneMovesAside() {
        // Drone 2 flies on beyond drone 1's goal: a drone hovering at the other's goal would be a new risk.
        Result r = simulate(List.of(utm(100, 0), utm(700, 0)), 5, List.of(utm(0, 0), utm(900, 0)), 10);
        assertThat(r.minDistanceM).isGreaterThan(CONFIG.collisionDistanceM());
        assertThat(r.transitions1).contains(Transition.T6_MOVE_ASIDE, Transition.T10_PASSED);
        assertThat(r.transitions2).contains(Transition.T13_PASS, Transition.T14_OVERTAKEN);
        assertBothBackToNormalAtTheirGoals(r);
    }

    @Test
    void perpendicularTheLowerDroneSaysGoOnPleaseWithoutMoving() {
        Result r = simulate(List.of(utm(0, 0), utm(400, 0)), 10, List.of(utm(200, 200), utm(200, -200)), 10);
        assertThat(r.minDistanceM).isGreaterThan(CONFIG.collisionDistanceM());
        assertThat(r.transitions1).contains(Transition.T5_GO_ON_PLEASE, Transition.T10_PASSED)
                .doesNotContain(Transition.T6_MOVE_ASIDE);
        assertThat(r.transitions2).contains(Transition.T13_PASS, Transition.T14_OVERTAKEN);
        assertBothBackToNormalAtTheirGoals(r);
    }

    private static void assertBothBackToNormalAtTheirGoals(Result r) {
        for (PointMass d : List.of(r.drone1, r.drone2)) {
            assertThat(d.detector.state()).as("drone %d", d.id).isEqualTo(ProtocolState.NORMAL);
            assertThat(d.finished()).as("drone %d finished its route", d.id).isTrue();
            assertThat(d.detector.eventCount()).as("drone %d risks solved", d.id).isEqualTo(1);
        }
    }

    private record Result(double minDistanceM, Set<Transition> transitions1, Set<Transition> transitions2,
                          PointMass drone1, PointMass drone2) {
    }

    private static Result simulate(List<UtmPoint> route1, double speed1, List<UtmPoint> route2, double speed2) {
        SwarmSimulation sim = new SwarmSimulation();
        PointMass d1 = sim.add(1, speed1, route1.toArray(UtmPoint[]::new));
        PointMass d2 = sim.add(2, speed2, route2.toArray(UtmPoint[]::new));
        sim.run(400);
        return new Result(sim.minDistanceM(), EnumSet.copyOf(d1.transitions), EnumSet.copyOf(d2.transitions), d1, d2);
    }
}
