package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.Map;
import org.collisionsim.report.RunResult;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * The 3-D and precise orders flown on the emulator, on virtual time, by {@link OrdersProbe}; the same probe and the
 * same bounds on real SITL in {@link SitlOrdersFlightTest}. The bounds are the (altitude held within 1 m, the
 * mission resumed at the same item, the velocity followed) and the SITL 3.5.7 figures of docs/orders-notes.md.
 */
@ResourceLock(Flights.ONE_FLIGHT_AT_A_TIME)
class OrdersFlightTest {

    @TempDir
    Path temp;

    @Test
    void theProbeOrdersTakeEffectAndArrive() throws Exception {
        Flights.Log log = new Flights.Log();
        RunSpec base = Flights.spec(Flights.scenario("1-perpendicular"), temp, temp.resolve("out"), "none",
                Experiment.CollisionPolicy.RECORD);
        RunSpec spec = new RunSpec(base.scenario(), base.backend(), base.experiment(), null, base.configDir(),
                base.outDir(), OrdersProbe.configured(), base.medium(), base.link(), base.collisions(),
                base.vehicles());
        RunResult r = new Runner().run(spec, log);
        assertMeasured(r, log);
    }

    /** What the probe must have measured on drone 1, on any vehicle. */
    static void assertMeasured(RunResult r, Object log) {
        assertThat(r.outcome()).as("%s", log).isEqualTo("completed");
        Map<String, Double> m = r.drones().get(0).measures();
        System.out.println("orders probe on " + r.backend() + ": " + m); // the figures docs/protocols.md quotes
        assertThat(m).as("%s", log).doesNotContainKey("failedStep").containsKey("currentInMission");
        // changeAltitude: within the mission, at the same item, held
        assertThat(m.get("altitudeItemBefore")).isEqualTo(2.0);
        assertThat(m.get("altitudeItemAfter")).isEqualTo(2.0);
        assertThat(m.get("altitudeModeAuto")).isEqualTo(1.0);
        assertThat(m.get("altitudeS")).as("10 m at up to 2.5 m/s").isBetween(3.0, 12.0);
        assertThat(m.get("altitudeHeldErrM")).as("held within 1 m").isLessThanOrEqualTo(1.0);
        // setVelocity, held past ArduCopter's 3 s timeout
        assertThat(m.get("velocityNorthMps")).isCloseTo(4.0, within(0.4));
        assertThat(m.get("velocityEastMps")).isCloseTo(0.0, within(0.4));
        assertThat(m.get("velocityUpMps")).isCloseTo(1.0, within(0.2));
        assertThat(m.get("velocityClimbMps")).as("the climb the drone reports, positive up").isCloseTo(1.0, within(0.3));
        assertThat(m.get("velocityModeGuided")).isEqualTo(1.0);
        // flyTo: arrived means there and settled
        assertThat(m.get("flyToS")).isBetween(5.0, 40.0);
        assertThat(m.get("flyToDistanceM")).isLessThanOrEqualTo(1.0);
        // setCurrentWaypoint out of the mission, then in it
        assertThat(m.get("currentOutOfMission")).isEqualTo(1.0);
        assertThat(m.get("backTowardsItem1M")).as("flew back towards item 1").isGreaterThan(5.0);
        assertThat(m.get("currentInMission")).isEqualTo(2.0);
    }
}
