package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/** The other built-in plug-ins flown: the DTN message reaches drone 2, MBCAP keeps head-on drones apart. */
@ResourceLock(Flights.ONE_FLIGHT_AT_A_TIME)
class PluginFlightTest {

    @TempDir
    Path temp;

    private final Flights.Log log = new Flights.Log();

    /** A completed run of the scenario with the protocol. */
    private RunResult fly(String scenario, String protocol) throws Exception {
        RunResult r = new Runner().run(Flights.spec(Flights.scenario(scenario), temp, temp.resolve(protocol),
                protocol, Experiment.CollisionPolicy.STOP), log);
        assertThat(r.outcome()).as(log::toString).isEqualTo("completed");
        assertThat(r.protocol()).isEqualTo(protocol);
        return r;
    }

    @Test
    void theDtnMessageOfDroneOneReachesDroneTwo() throws Exception {
        RunResult r = fly("1-perpendicular", "dtn");
        DroneResult source = r.drones().get(0);
        DroneResult other = r.drones().get(1);
        assertThat(source.counters()).containsEntry("gotMessage", 1L).containsEntry("hops", 0L)
                .containsEntry("delayMs", 0L);
        assertThat(source.counters().get("datagramsSent")).as("hellos and the message").isGreaterThan(100);
        // Unrestricted link, drones side by side: drone 2 has it after a hello period or two.
        assertThat(other.counters()).containsEntry("gotMessage", 1L).containsEntry("hops", 1L);
        assertThat(other.counters().get("delayMs")).isBetween(0L, 5_000L);
        assertThat(other.stateTimesS().get("WAITING")).isLessThan(5.0);
        assertThat(other.stateTimesS().get("HOLDING")).isGreaterThan(100.0);
        assertThat(log.toString()).contains("drone 2: got the message from drone 1 after");
    }

    @Test
    void mbcapKeepsHeadOnDronesApartWithItsSmallerMoveAside() throws Exception {
        RunResult r = fly("2-head-on", "mbcap");
        assertThat(r.collisions()).as(log::toString).isEmpty();
        assertThat(r.minSeparationM()).as(log::toString).isGreaterThan(5.0);
        assertThat(r.drones()).allSatisfy(d -> assertThat(d.risksSolved()).isEqualTo(1));
        assertThat(r.configuration()).containsEntry("protocol.safe.distanceM", "6")
                .containsEntry("protocol.beacon.maxPoints", "21");
    }
}
