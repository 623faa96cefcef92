package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.stream.Stream;
import org.collisionsim.cli.Main;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.junit.jupiter.params.provider.ValueSource;
import picocli.CommandLine;

/**
 * Issue 8: three to five drones meeting at once, flown on the emulator with the thesis protocol and collisions
 * recorded: none may collide. Encounters from {@code scenario random} (short routes, all arriving together),
 * and the shipped swarm scenarios.
 */
@ResourceLock(Flights.ONE_FLIGHT_AT_A_TIME)
class SwarmFlightTest {

    @TempDir
    Path temp;

    static Stream<Arguments> encounters() {
        // 5 drones, seed 1: it once ended in an emergency landing through a chain of waits (issue 8), before a wait
        // for a third ended as soon as the way is clear
        // 4 drones, seed 2 collided (4.2 m) on virtual time: shipped as missions/multi/sweep-d4-s002, flown below
        // From the 504-encounter sweep (docs/validation.md): 5 drones seed 77 and 6 drones seed 38 landed 5 drones each
        // (rings of hovering drones), 7 drones seed 2 and 8 drones seed 36 hovered until the 3-hour test timeout
        return Stream.of(Arguments.of(3, 1), Arguments.of(3, 2), Arguments.of(4, 1), Arguments.of(5, 1),
                Arguments.of(5, 77), Arguments.of(6, 38), Arguments.of(7, 2), Arguments.of(8, 36));
    }

    @ParameterizedTest(name = "{0} drones, seed {1}")
    @MethodSource("encounters")
    void aGeneratedEncounterEndsWithoutCollision(int drones, int seed) throws Exception {
        Path folder = temp.resolve("r" + drones + "-s" + seed);
        int code = new CommandLine(new Main()).execute("scenario", "random", "--drones", "" + drones, "--seed",
                "" + seed, "--route-m", "300", "--window-s", "0", "--out", folder.toString());
        assertThat(code).isZero();
        flyWithoutCollision(folder);
    }

    /*
     * 4-compass collided once on this unrestricted link (3 and 4 at 4.98 m, seed 7) through the resume race of issue
     * 8: a drone resumed without checking the way ahead. 5-random-s4 ended in two emergency landings (a chain of
     * waits) on 802.11a. The sweep's (docs/validation.md): d4-s002 and d5-s002 collided at 4.2 m (a drone landing at
     * its last waypoint predicted nothing beyond it), d8-s032 at 4.3 m (a drone moving aside into a hovering third),
     * d6-s032 hovered for 3 hours (four drones handing each other on, each hand-on restarting G_timeout).
     */
    @ParameterizedTest
    @ValueSource(strings = {"3-head-on-and-crossing", "4-compass", "5-random-s4", "sweep-d4-s002", "sweep-d5-s002",
            "sweep-d8-s032", "sweep-d6-s032"})
    void aShippedSwarmScenarioEndsWithoutCollision(String name) throws Exception {
        flyWithoutCollision(Path.of("missions", "multi", name));
    }

    /*
     * Open cases of issue 8, found by 240 encounters beyond the sweep (generator seeds 85-124, docs/validation.md):
     * rings of hovering drones that end in emergency landings (d6-s107: drones 1 and 2; d8-s098: drone 1). What
     * must hold there too: no collision, every drone down, the run completed.
     */
    @ParameterizedTest
    @ValueSource(strings = {"sweep-d6-s107", "sweep-d8-s098"})
    void anOpenRingEndsInEmergencyLandingsWithoutCollision(String name) throws Exception {
        fly(Path.of("missions", "multi", name), true);
    }

    private void flyWithoutCollision(Path folder) throws Exception {
        fly(folder, false);
    }

    private void fly(Path folder, boolean emergencyLandingsAllowed) throws Exception {
        Flights.Log log = new Flights.Log();
        RunResult r = new Runner().run(Flights.spec(Flights.load(folder), temp, temp.resolve("out"), true,
                Experiment.CollisionPolicy.RECORD), log);
        assertThat(r.collisions()).as(log::toString).isEmpty();
        assertThat(r.outcome()).as(log::toString).isEqualTo("completed");
        assertThat(r.drones()).as(log::toString).allSatisfy(d -> assertThat(d.landed()).isTrue());
        if (!emergencyLandingsAllowed) {
            assertThat(r.drones()).as(log::toString).extracting(DroneResult::emergencyLanded).containsOnly(false);
        }
    }
}
