package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.net.InetSocketAddress;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mission.Mission;
import org.collisionsim.mission.MissionItem;
import org.collisionsim.mission.Scenario;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;
import org.collisionsim.report.TrackSample;
import org.collisionsim.vehicle.Vehicle;
import org.collisionsim.vehicle.VehicleBackend;
import org.collisionsim.vehicle.emulator.EmulatedCopterVehicle;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.api.io.TempDir;

/** A drone lost mid-run, or one that refuses an order, aborts the run: the others land, the results are written. */
@ResourceLock(Flights.ONE_FLIGHT_AT_A_TIME)
class AbortTest {

    @TempDir
    Path temp;

    /** The real emulated backend, keeping the vehicles it makes so that a test can kill one. */
    private static final class KeepingBackend implements VehicleBackend {
        final VehicleBackend real;
        final Map<Integer, Vehicle> vehicles = new ConcurrentHashMap<>();

        KeepingBackend(VehicleBackend real) {
            this.real = real;
        }

        @Override
        public String name() {
            return real.name();
        }

        @Override
        public Vehicle create(int droneId, GeoPoint home, double headingDeg, InetSocketAddress controllerUdp) {
            Vehicle v = real.create(droneId, home, headingDeg, controllerUdp);
            vehicles.put(droneId, v);
            return v;
        }

        EmulatedCopterVehicle emulated(int droneId) {
            return (EmulatedCopterVehicle) vehicles.get(droneId);
        }

        @Override
        public void close() {
            real.close();
        }
    }

    private KeepingBackend backend;

    private Runner keepingRunner() {
        return new Runner((spec, scheduler) -> backend = new KeepingBackend(Runner.backend(spec, scheduler)));
    }

    @Test
    void aDroneThatGoesSilentInFlightAbortsTheRunAndTheOtherLands() throws Exception {
        Path out = temp.resolve("out");
        Flights.Log log = new Flights.Log();
        ExperimentListener killer = new ForwardingListener(log) {
            @Override
            public void waypointReached(int droneId, int seq, double simS) {
                super.waypointReached(droneId, seq, simS);
                if (droneId == 1 && seq == 2) {
                    // half way, in AUTO at cruise speed: its flight controller stops for good
                    backend.vehicles.get(1).close();
                }
            }
        };
        RunResult r = keepingRunner().run(Flights.spec(withHalfWayPoint(Flights.scenario("1-perpendicular")), temp,
                out, false, Experiment.CollisionPolicy.STOP), killer);

        assertThat(r.outcome()).as(log::toString).isEqualTo("aborted");
        assertThat(Outcome.valueOf(r.outcome().toUpperCase(java.util.Locale.ROOT)).exitCode()).isEqualTo(4);
        // a silent emulated copter does not "die" (that is a failed socket): its stillness is what gives it away
        assertThat(r.abortReason()).as(log::toString).isEqualTo("drone 1 stopped answering (no MAVLink message for the link timeout)");
        DroneResult d1 = r.drones().get(0);
        DroneResult d2 = r.drones().get(1);
        assertThat(d1.landed()).isFalse();
        assertThat(d2.landed()).as(log::toString).isTrue();
        // landed by the abort, before the end of its mission (~166 s)
        assertThat(d2.flightTimeS()).isLessThan(165.0);
        assertThat(backend.emulated(2).state().armed()).isFalse();
        assertThat(backend.emulated(2).state().relativeAltM()).isLessThan(0.5);
        assertThat(last(d2.track()).mode()).isEqualTo("LAND");

        JsonNode json = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        assertThat(json.get("outcome").asText()).isEqualTo("aborted");
        assertThat(json.get("abortReason").asText()).isEqualTo(r.abortReason());
        assertThat(json.get("drones").get(0).get("landed").asBoolean()).isFalse();
        assertThat(json.get("drones").get(1).get("landed").asBoolean()).isTrue();
        assertThat(out.resolve("summary.txt")).content().contains("aborted");
        assertThat(out.resolve("drone-1.csv")).exists();
        assertThat(out.resolve("drone-2.csv")).exists();
    }

    @Test
    void aRefusedTakeOffAbortsTheRunAndTheOtherDroneLands() throws Exception {
        Scenario thesis = Flights.scenario("1-perpendicular");
        // a take-off to 0 m: the flight controller answers NAV_TAKEOFF with FAILED
        Mission m1 = thesis.mission(1);
        List<MissionItem> items = new ArrayList<>(m1.items());
        items.set(0, items.get(0).withAltM(0));
        Scenario scenario = new Scenario(thesis.name(), thesis.folder(),
                List.of(new Mission(m1.name(), m1.source(), items), thesis.mission(2)), thesis.speedsMps());
        Path out = temp.resolve("out");
        Flights.Log log = new Flights.Log();
        RunResult r = keepingRunner().run(Flights.spec(scenario, temp, out, false,
                Experiment.CollisionPolicy.STOP), log);

        assertThat(r.outcome()).as(log::toString).isEqualTo("aborted");
        assertThat(r.abortReason()).as(log::toString).isEqualTo("drone 1 take-off failed: FAILED");
        assertThat(r.testDurationS()).isZero();
        // drone 2 was on its way up (its take-off order may still have been under way): it is down and disarmed
        assertThat(r.drones().get(1).track()).extracting(TrackSample::mode).contains("GUIDED");
        for (int id = 1; id <= 2; id++) {
            assertThat(backend.emulated(id).state().armed()).as("drone %d armed", id).isFalse();
            assertThat(backend.emulated(id).state().relativeAltM()).as("drone %d altitude", id).isLessThan(0.5);
        }

        JsonNode json = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        assertThat(json.get("outcome").asText()).isEqualTo("aborted");
        assertThat(json.get("abortReason").asText()).isEqualTo("drone 1 take-off failed: FAILED");
    }

    /** Drone 1 passes a waypoint half way, so the test can act in the middle of its flight. */
    @Test
    void aDroneThatLandsBeforeTheEndOfItsMissionAbortsTheRun() throws Exception {
        // Drone 1's mission holds a LAND half way: the flight controller lands there, disarms and flies no more
        Scenario thesis = Flights.scenario("1-perpendicular");
        Mission m1 = thesis.mission(1);
        GeoPoint a = m1.items().get(0).position();
        GeoPoint b = m1.items().get(1).position();
        MissionItem landHalfWay = new MissionItem(MissionItem.CMD_NAV_LAND, MissionItem.FRAME_GLOBAL_RELATIVE_ALT,
                0, 0, 0, 0, (a.latDeg() + b.latDeg()) / 2, (a.lonDeg() + b.lonDeg()) / 2, 0, true);
        Scenario scenario = new Scenario(thesis.name(), thesis.folder(), List.of(new Mission(m1.name(), m1.source(),
                List.of(m1.items().get(0), landHalfWay, m1.items().get(1))), thesis.mission(2)), thesis.speedsMps());
        Flights.Log log = new Flights.Log();
        RunResult r = keepingRunner().run(Flights.spec(scenario, temp, temp.resolve("out"), false,
                Experiment.CollisionPolicy.STOP), log);

        assertThat(r.outcome()).as(log::toString).isEqualTo("aborted");
        assertThat(r.abortReason()).as(log::toString).startsWith("drone 1 landed after waypoint")
                .endsWith("of 3, before the end of its mission");
        assertThat(r.drones().get(0).landed()).isTrue();
        assertThat(r.drones().get(1).landed()).as(log::toString).isTrue();
        assertThat(backend.emulated(2).state().armed()).isFalse();
    }

    private static Scenario withHalfWayPoint(Scenario s) {
        Mission m = s.mission(1);
        GeoPoint a = m.items().get(0).position();
        GeoPoint b = m.items().get(1).position();
        GeoPoint mid = new GeoPoint((a.latDeg() + b.latDeg()) / 2, (a.lonDeg() + b.lonDeg()) / 2, a.altM());
        List<MissionItem> items = List.of(m.items().get(0), MissionItem.waypoint(mid), m.items().get(1));
        return new Scenario(s.name(), s.folder(), List.of(new Mission(m.name(), m.source(), items), s.mission(2)),
                s.speedsMps());
    }

    private static TrackSample last(List<TrackSample> track) {
        assertThat(track).isNotEmpty();
        return track.get(track.size() - 1);
    }
}
