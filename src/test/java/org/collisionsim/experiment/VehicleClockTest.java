package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.net.InetSocketAddress;
import java.nio.file.Path;
import org.collisionsim.clock.ScaledClock;
import org.collisionsim.geo.GeoPoint;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.Vehicle;
import org.collisionsim.vehicle.VehicleBackend;
import org.collisionsim.vehicle.emulator.EmulatedBackend;
import org.collisionsim.vehicle.emulator.EmulatorOptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.api.io.TempDir;

/**
 * Vehicles that keep their own time and lag behind the simulation clock (as a starved SITL process does): the
 * run's times come from their boot time. Emulated copters on a clock running at 0.6 of the run's stand in for
 * them.
 */
@ResourceLock(Flights.ONE_FLIGHT_AT_A_TIME)
class VehicleClockTest {

    private static final double LAG = 0.6;

    @TempDir
    Path temp;

    @Test
    void aLaggingVehicleStillReportsItsOwnFlightTime() throws Exception {
        Flights.Log log = new Flights.Log();
        RunResult r = new Runner((spec, scheduler) -> new Lagging(new EmulatedBackend(
                new ScaledClock(spec.experiment().speedup() * LAG), EmulatorOptions.arduCopter357())))
                .run(Flights.scaled(Flights.spec(Flights.scenario("1-perpendicular"), temp, temp.resolve("out"),
                        false, Experiment.CollisionPolicy.STOP)), log);

        assertThat(r.outcome()).as(log::toString).isEqualTo("completed");
        for (DroneResult d : r.drones()) {
            // the emulator flies 1-perpendicular in about 166 s of its own time (SITL's figure), longer on the run's clock
            assertThat(d.flightTimeS()).as("drone %d", d.id()).isBetween(160.0, 175.0);
            assertThat(d.stateTimesS().get("NORMAL")).isCloseTo(d.flightTimeS(), within(0.01));
        }
        String rates = r.configuration().get("vehicleClockRateDuringTest");
        assertThat(rates).as("the lag is reported").matches("1:0\\.\\d{3},2:0\\.\\d{3}");
        for (String rate : rates.split(",")) {
            assertThat(Double.parseDouble(rate.substring(2))).isCloseTo(LAG, within(0.05));
        }
        assertThat(log.toString()).contains("times are read from its own clock");
    }

    /** The emulated backend, saying its vehicles keep their own time. */
    private record Lagging(EmulatedBackend backend) implements VehicleBackend {
        @Override
        public String name() {
            return backend.name();
        }

        @Override
        public Vehicle create(int droneId, GeoPoint home, double headingDeg, InetSocketAddress controllerUdp) {
            return backend.create(droneId, home, headingDeg, controllerUdp);
        }

        @Override
        public boolean ownClock() {
            return true;
        }

        @Override
        public void close() {
            backend.close();
        }
    }
}
