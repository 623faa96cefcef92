package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Path;
import org.collisionsim.report.CollisionRecord;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.api.io.TempDir;

/** 2-head-on: the drones collide without the protocol and do not with it (SPEC §9). */
@ResourceLock(Flights.ONE_FLIGHT_AT_A_TIME)
class AvoidanceFlightTest {

    @TempDir
    Path temp;

    @Test
    void withTheProtocolDroneOneMovesAsideAndBothLandWithoutCollision() throws Exception {
        Flights.Log log = new Flights.Log();
        RunResult r = new Runner().run(Flights.spec(Flights.scenario("2-head-on"), temp, temp.resolve("with"), true,
                Experiment.CollisionPolicy.STOP), log);

        assertThat(r.outcome()).as(log::toString).isEqualTo("completed");
        assertThat(r.protocol()).isEqualTo("thesis");
        assertThat(r.collisions()).as(log::toString).isEmpty();
        assertThat(r.minSeparationM()).isGreaterThan(5.0);
        // both stop first (the thesis' rule), then 1 moves aside and waits while 2 passes: a chain of two
        assertThat(r.waits().edges()).extracting(w -> w.droneId() + "->" + w.forId()).containsExactly("1->2", "2->1");
        assertThat(r.waits().edges().get(0).seconds()).isGreaterThan(10.0);
        assertThat(r.waits().longestChain()).isEqualTo(2);
        assertThat(r.waits().riskEpisodes()).containsEntry(1, 1).containsEntry(2, 1);
        assertThat(temp.resolve("with").resolve("plots").resolve("waits.png")).isNotEmptyFile();
        DroneResult d1 = r.drones().get(0);
        DroneResult d2 = r.drones().get(1);
        assertThat(d1.landed()).isTrue();
        assertThat(d2.landed()).isTrue();
        assertThat(d1.waypointsReached()).isEqualTo(2);
        assertThat(d2.waypointsReached()).isEqualTo(2);
        // the lower id gives way: it is on drone 2's route, so it must move aside
        assertThat(d1.stateTimesS().get("MOVING_ASIDE")).as(log::toString).isGreaterThan(0.0);
        assertThat(d2.stateTimesS().get("PASSING_BY") + d2.stateTimesS().get("STAND_STILL")).as(log::toString)
                .isGreaterThan(0.0);
        assertThat(d1.emergencyLanded()).isFalse();
        assertThat(d2.emergencyLanded()).isFalse();
        assertThat(d1.risksSolved()).isGreaterThanOrEqualTo(1);
        assertThat(r.beacons().delivered()).isGreaterThan(0);
        // avoiding costs time: drone 1 flies longer than the ~166 s of the mission alone
        assertThat(d1.flightTimeS()).isGreaterThan(180.0);
    }

    @Test
    void withoutTheProtocolTheDronesCollideAndTheCollisionIsRecorded() throws Exception {
        Flights.Log log = new Flights.Log();
        Path out = temp.resolve("without");
        RunResult r = new Runner().run(Flights.spec(Flights.scenario("2-head-on"), temp, out, false,
                Experiment.CollisionPolicy.RECORD), log);

        assertThat(r.outcome()).as(log::toString).isEqualTo("completed");
        assertThat(r.collisions()).as(log::toString).hasSize(1);
        CollisionRecord c = r.collisions().get(0);
        assertThat(c.droneA()).isEqualTo(1);
        assertThat(c.droneB()).isEqualTo(2);
        assertThat(c.distanceM()).isLessThan(5.0);
        // they meet half way along 1.5 km at 10 m/s
        assertThat(c.timeS()).isBetween(60.0, 110.0);
        assertThat(r.drones()).allSatisfy(d -> assertThat(d.landed()).isTrue());

        JsonNode json = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        JsonNode collision = json.get("collisions").get(0);
        assertThat(collision.get("drones").get(0).asInt()).isEqualTo(1);
        assertThat(collision.get("drones").get(1).asInt()).isEqualTo(2);
        assertThat(collision.get("timeS").asDouble()).isEqualTo(Math.round(c.timeS() * 1000) / 1000.0);
        assertThat(collision.get("distanceM").isNumber()).isTrue();
    }
}
