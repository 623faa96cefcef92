package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Path;
import org.collisionsim.api.InputException;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.LinkFaults;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Whole runs over faulty MAVLink links (virtual time, the emulator's in-memory links): every phase completes by the
 * MAVLink protocols' own timeouts and retries, the re-sends are counted, and a link that dies is a lost drone.
 */
class MavlinkFaultTest {

    @TempDir
    Path temp;

    private RunResult fly(String faults, Flights.Log log) throws Exception {
        RunSpec spec = Flights.spec(Flights.scenario("2-head-on"), temp, temp.resolve("out"), true,
                Experiment.CollisionPolicy.STOP);
        return new Runner().run(new RunSpec(spec.scenario(), spec.backend(),
                spec.experiment().withMavlinkFaults(LinkFaults.parse("--mavlink-fault", faults)), spec.sitlBinary(),
                spec.configDir(), spec.outDir(), spec.protocol(), spec.medium(), spec.link(), spec.collisions()), log);
    }

    @Test
    void withThirtyPercentLossEachWayEveryPhaseCompletesAndTheResendsAreCounted() throws Exception {
        Flights.Log log = new Flights.Log();
        RunResult r = fly("loss=0.3", log);

        assertThat(r.outcome()).as(log::toString).isEqualTo("completed");
        // set-up, take-off, start and the protocol's stop, move aside and resume all went through
        assertThat(r.drones()).allSatisfy(d -> {
            assertThat(d.landed()).isTrue();
            assertThat(d.waypointsReached()).isEqualTo(2);
            assertThat(d.risksSolved()).isPositive();
            assertThat(d.mavlinkResends()).as("drone %d re-sends", d.id()).isPositive();
        });
        assertThat(r.collisions()).isEmpty();
        JsonNode json = new ObjectMapper().readTree(temp.resolve("out/summary.json").toFile());
        assertThat(json.get("drones").get(0).get("mavlinkResends").asLong()).isPositive();
        assertThat(json.get("configuration").get("mavlinkFaults").asText()).startsWith("loss=0.3,");
    }

    @Test
    void duplicatedReorderedAndLateFramesStillFlyTheRun() throws Exception {
        Flights.Log log = new Flights.Log();
        RunResult r = fly("loss=0.1,dup=0.2,reorder=0.2,delay=30,jitter=20", log);

        assertThat(r.outcome()).as(log::toString).isEqualTo("completed");
        assertThat(r.drones()).allSatisfy(d -> assertThat(d.risksSolved()).isPositive());
        assertThat(r.collisions()).isEmpty();
    }

    @Test
    void aLinkThatGoesDeadMidTestIsALostDroneAndTheRunAbortsCleanly() throws Exception {
        Flights.Log log = new Flights.Log();
        RunResult r = fly("loss=1,after=60", log);

        assertThat(r.outcome()).as(log::toString).isEqualTo("aborted");
        assertThat(r.abortReason()).contains("stopped answering");
        assertThat(temp.resolve("out/summary.json")).isNotEmptyFile();
        assertThat(temp.resolve("out/drone-1.csv")).isNotEmptyFile();
    }

    @Test
    void badFaultsAreOneLine() {
        assertThat(bad("loss=2")).isEqualTo("--mavlink-fault: loss must be in [0, 1], got 2");
        assertThat(bad("delay=-5")).isEqualTo("--mavlink-fault: delay must be in [0, 60000 ms], got -5");
        assertThat(bad("loss=0.1,flood=3")).startsWith("--mavlink-fault: expected loss=P,").endsWith("got 'flood=3'");
        assertThat(bad("dup=lots")).isEqualTo("--mavlink-fault: dup is not a number: 'lots'");
    }

    private static String bad(String spec) {
        try {
            LinkFaults.parse("--mavlink-fault", spec);
            throw new AssertionError("accepted " + spec);
        } catch (InputException e) {
            return e.getMessage();
        }
    }
}
