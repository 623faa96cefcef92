package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.net.InetSocketAddress;
import java.nio.file.Path;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.Vehicle;
import org.collisionsim.vehicle.VehicleBackend;
import org.collisionsim.vehicle.MavEndpoint;
import org.collisionsim.vehicle.emulator.EmulatorHost;
import org.collisionsim.vehicle.emulator.HostedCopter;
import org.collisionsim.vehicle.sitl.SitlBackend;
import org.collisionsim.vehicle.emulator.EmulatorOptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.api.io.TempDir;

/**
 * Vehicles that keep their own time and lag behind the simulation clock (as a starved SITL process does): the
 * run's times come from their boot time. Emulated copters outside the run, on a host of their own paced at 0.6 of
 * the run's speed-up and reached over UDP as SITL is, stand in for them.
 */
@ResourceLock(Flights.ONE_FLIGHT_AT_A_TIME)
class VehicleClockTest {

    private static final double LAG = 0.6;

    @TempDir
    Path temp;

    @Test
    void aLaggingVehicleStillReportsItsOwnFlightTime() throws Exception {
        Flights.Log log = new Flights.Log();
        RunResult r = new Runner((spec, scheduler) -> new Lagging(laggingHost(spec.experiment().speedup())))
                .run(outsideTheJvm(Flights.scaled(Flights.spec(Flights.scenario("1-perpendicular"), temp,
                        temp.resolve("out"), false, Experiment.CollisionPolicy.STOP))), log);

        assertThat(r.outcome()).as(log::toString).isEqualTo("completed");
        for (DroneResult d : r.drones()) {
            // the emulator flies 1-perpendicular in about 166 s of its own time (SITL's), longer on the run's clock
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

    /** A backend whose vehicles the controller reaches over sockets, as SITL's. */
    private static RunSpec outsideTheJvm(RunSpec spec) {
        return new RunSpec(spec.scenario(), SitlBackend.NAME, spec.experiment(), spec.sitlBinary(), spec.configDir(),
                spec.outDir(), spec.protocol(), spec.medium(), spec.link(), spec.collisions(), spec.vehicles());
    }

    private static EmulatorHost laggingHost(double speedup) {
        try {
            return new EmulatorHost(speedup * LAG, EmulatorOptions.arduCopter357(), w -> { });
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    /** Copters on a host of their own, over UDP: vehicles that keep their own time. */
    private record Lagging(EmulatorHost host) implements VehicleBackend {
        @Override
        public String name() {
            return "emulated";
        }

        @Override
        public Vehicle create(int droneId, GeoPoint home, double headingDeg, InetSocketAddress controllerUdp) {
            return new Vehicle() {
                private HostedCopter copter;

                @Override
                public int droneId() {
                    return droneId;
                }

                @Override
                public void start() throws java.io.IOException {
                    copter = host.addUdp(home, headingDeg, controllerUdp);
                }

                @Override
                public MavEndpoint endpoint() {
                    return new MavEndpoint.Udp(copter.localAddress());
                }

                @Override
                public java.util.concurrent.CompletableFuture<String> died() {
                    return copter.died();
                }

                @Override
                public void close() {
                    if (copter != null) {
                        copter.close();
                    }
                }
            };
        }

        @Override
        public boolean ownClock() {
            return true;
        }

        @Override
        public void close() {
            host.close();
        }
    }
}
