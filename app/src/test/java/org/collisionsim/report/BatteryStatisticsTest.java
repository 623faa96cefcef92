package org.collisionsim.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** Δt statistics, collision rates and worst seeds over a Monte-Carlo battery's seeds. */
class BatteryStatisticsTest {

    private static RunResult run(String protocol, long seed, String outcome, double flight1, double flight2,
                                 boolean emergency2, double minSepM, boolean collided) {
        List<DroneResult> drones = List.of(
                new DroneResult(1, 10, flight1, true, 2, Map.of("NORMAL", flight1), 0, false, List.of()),
                new DroneResult(2, 10, flight2, true, 2, Map.of("NORMAL", flight2), 0, emergency2, List.of()));
        List<CollisionRecord> collisions = collided ? List.of(CollisionRecord.of(1, 2, 80, minSepM, 0)) : List.of();
        return new RunResult("2-head-on", "emulated", protocol, 20, seed, outcome, null, 200, drones, collisions,
                minSepM, minSepM, Double.NaN, BeaconStats.NONE, Map.of(), List.of(), null, Waits.NONE);
    }

    /** Seeds 1..4: drone 1's Δt 10, 20, 30, 40 s; seed 3 aborted without avoidance (no Δt); seed 4 collided. */
    private static List<BatteryStatistics.SeedPair> pairs() {
        List<BatteryStatistics.SeedPair> pairs = new ArrayList<>();
        double[] delta = {10, 20, 30, 40, 50};
        for (int seed = 1; seed <= 5; seed++) {
            pairs.add(new BatteryStatistics.SeedPair(seed,
                    run("on", seed, "completed", 180 + delta[seed - 1], 190, seed == 2, 8 + seed, false),
                    run("off", seed, seed == 3 ? "aborted" : "completed", 180, 185, false, seed == 4 ? 0.5 : 6,
                            seed == 4)));
        }
        return pairs;
    }

    @Test
    void deltaHasMeanSpreadRangeAndStudentInterval() {
        BatteryStatistics.Delta d = BatteryStatistics.of("2-head-on", pairs()).drones().get(0);

        // the aborted seed 3 has no Δt: 10, 20, 40, 50
        assertThat(d.pairs()).isEqualTo(4);
        assertThat(d.meanS()).isCloseTo(30, within(1e-9));
        assertThat(d.sdS()).isCloseTo(Math.sqrt(1000 / 3.0), within(1e-9));
        assertThat(d.minS()).isEqualTo(10);
        assertThat(d.maxS()).isEqualTo(50);
        // t(0.975, 3) = 3.182446
        double half = 3.182446 * Math.sqrt(1000 / 3.0) / 2;
        assertThat(d.ciLowS()).isCloseTo(30 - half, within(1e-4));
        assertThat(d.ciHighS()).isCloseTo(30 + half, within(1e-4));
        assertThat(d.worstSeed()).isEqualTo(5);
    }

    @Test
    void collisionRatesHaveWilsonIntervalsAndWorstSeeds() {
        BatteryStatistics.Scenario s = BatteryStatistics.of("2-head-on", pairs());

        assertThat(s.seeds()).isEqualTo(5);
        assertThat(s.collisionsWith().events()).isZero();
        // Wilson 95 % for 0 of 5: [0, 0.4345]
        assertThat(s.collisionsWith().high()).isCloseTo(0.4345, within(1e-4));
        assertThat(s.collisionsWith().worstSeed()).as("smallest separation with avoidance").isEqualTo(1);
        assertThat(s.collisionsWithout().events()).isEqualTo(1);
        assertThat(s.collisionsWithout().rate()).isCloseTo(0.2, within(1e-9));
        // Wilson 95 % for 1 of 5: [0.0362, 0.6245]
        assertThat(s.collisionsWithout().low()).isCloseTo(0.0362, within(1e-4));
        assertThat(s.collisionsWithout().high()).isCloseTo(0.6245, within(1e-4));
        assertThat(s.collisionsWithout().worstSeed()).isEqualTo(4);
        assertThat(s.aborted().events()).isEqualTo(1);
        assertThat(s.aborted().runs()).isEqualTo(10);
        assertThat(s.aborted().worstSeed()).isEqualTo(3);
        assertThat(s.separationsWith().minM()).isEqualTo(9);
        BatteryStatistics.Delta drone2 = s.drones().get(1);
        assertThat(drone2.emergencyLandings()).isEqualTo(1);
        assertThat(drone2.emergencySeed()).isEqualTo(2);
    }

    @Test
    void oneSeedHasAMeanButNoSpread() {
        BatteryStatistics.Delta d = BatteryStatistics.of("x", pairs().subList(0, 1)).drones().get(0);
        assertThat(d.meanS()).isEqualTo(10);
        assertThat(d.sdS()).isNaN();
        assertThat(d.ciLowS()).isNaN();
    }

    /** A seed whose protocol failed on drone 1: out of the Δt (not the protocol's own flight), counted apart. */
    @Test
    void aProtocolFailureIsCountedAndLeftOutOfTheDelta() {
        List<BatteryStatistics.SeedPair> pairs = new ArrayList<>(pairs());
        RunResult failed = run("on", 6, "completed-with-failure", 300, 190, false, 9, false);
        List<DroneResult> drones = new ArrayList<>(failed.drones());
        DroneResult one = drones.get(0);
        drones.set(0, new DroneResult(1, 10, 300, true, 2, one.stateTimesS(), 0, false, List.of(), Map.of(),
                "protocol x threw java.lang.IllegalStateException in timer; it no longer runs on this drone", 0));
        failed = new RunResult("2-head-on", "emulated", "on", 20, 6, failed.outcome(), null, 300, drones, List.of(),
                9, 9, Double.NaN, BeaconStats.NONE, Map.of(), List.of(), null, Waits.NONE);
        pairs.add(new BatteryStatistics.SeedPair(6, failed, run("off", 6, "completed", 180, 185, false, 6, false)));

        BatteryStatistics.Scenario s = BatteryStatistics.of("2-head-on", pairs);
        assertThat(s.drones().get(0).pairs()).isEqualTo(4);
        assertThat(s.protocolFailures().events()).isEqualTo(1);
        assertThat(s.protocolFailures().runs()).as("the runs with avoidance").isEqualTo(6);
        assertThat(s.protocolFailures().worstSeed()).isEqualTo(6);
        assertThat(BatteryReport.statisticsTable(List.of(s))).contains("protocol failed (seed)", "1/6 (6)");
        assertThat(BatteryReport.table(List.of(new BatteryReport.Entry("2-head-on", failed, pairs.get(5)
                .withoutAvoidance())))).contains("completed, protocol failed on drone 1, no collision w/o");
    }

    @Test
    void theTableShowsEveryFigure() {
        String table = BatteryReport.statisticsTable(List.of(BatteryStatistics.of("2-head-on", pairs())));
        assertThat(table).contains("2-head-on", "+30.0 s", "18.3 s", "+10.0 s", "+50.0 s", "1/5 (2)",
                "0/5 0% [0, 43]%", "1/5 20% [4, 62]%", "1/10 (3)");
    }
}
