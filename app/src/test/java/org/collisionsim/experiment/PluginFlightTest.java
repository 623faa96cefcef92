package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/** The other built-in plug-ins flown: the DTN drones' messages reach each other, MBCAP keeps head-on drones apart. */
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
    void theDtnDronesMessagesReachEachOtherDirectly() throws Exception {
        RunResult r = fly("1-perpendicular", "dtn");
        // Unrestricted link: every message goes to the other drone, its destination, within a tick or two.
        long created = 0;
        long delivered = 0;
        for (DroneResult d : r.drones()) {
            assertThat(d.counters().get("created")).as("drone %d", d.id()).isGreaterThan(5);
            assertThat(d.counters().get("hellosSent")).isGreaterThan(100);
            assertThat(d.measures().get("hopsMean")).isEqualTo(1.0);
            assertThat(d.measures().get("latencyMaxS")).isLessThan(2.0);
            assertThat(d.stateTimesS().get("NORMAL")).isGreaterThan(100.0);
            created += d.counters().get("created");
            delivered += d.counters().get("delivered");
        }
        assertThat(delivered).as("all but those made in the last instants").isBetween(created - 2, created);
        assertThat(r.configuration()).containsEntry("protocol.dtn.router", "epidemic");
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
