package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.api.io.TempDir;

/** MAVController and two emulated drones fly 1-perpendicular from boot to landing through the Runner. */
@ResourceLock(Flights.ONE_FLIGHT_AT_A_TIME)
class EmulatedFlightTest {

    /**
     * The emulator flies each 1-perpendicular mission (take-off 5 m, start of the test to disarmed) in about 166 s, as
     * ArduCopter 3.5.7 SITL does on its own clock (166.2–166.8 s; EmulatorPinnedToSitlTest holds it to 1 %).
     */
    private static final double MIN_FLIGHT_S = 160;
    private static final double MAX_FLIGHT_S = 175;

    @TempDir
    Path temp;

    @Test
    void perpendicularFlightLandsBothDronesAndWritesEveryResultFile() throws Exception {
        Path out = temp.resolve("out");
        Flights.Log log = new Flights.Log();
        RunResult result = new Runner().run(Flights.spec(Flights.scenario("1-perpendicular"), temp, out, false,
                Experiment.CollisionPolicy.STOP), log);

        assertThat(result.outcome()).as(log::toString).isEqualTo("completed");
        assertThat(result.abortReason()).isNull();
        assertThat(result.collisions()).isEmpty();
        assertThat(result.drones()).extracting(DroneResult::id).containsExactly(1, 2);
        for (DroneResult d : result.drones()) {
            assertThat(d.landed()).as("drone %d landed", d.id()).isTrue();
            assertThat(d.waypointsReached()).as("drone %d waypoints", d.id()).isEqualTo(2);
            assertThat(d.flightTimeS()).as("drone %d flight time", d.id()).isBetween(MIN_FLIGHT_S, MAX_FLIGHT_S);
            // the protocol (none) learns of the test start on its drone's own strand, a moment after the engine
            assertThat(d.stateTimesS().get("NORMAL")).isCloseTo(d.flightTimeS(), within(0.1));
        }
        // SITL: the two missions pass about 27 m apart
        assertThat(result.minSeparationM()).isBetween(15.0, 40.0);

        assertSummaryJson(out.resolve("summary.json"), result);
        assertThat(Files.readString(out.resolve("summary.txt"))).contains("1-perpendicular", "completed",
                "No collision.");
        for (DroneResult d : result.drones()) {
            assertTrack(out.resolve("drone-" + d.id() + ".csv"));
        }
        try (Stream<Path> files = Files.list(out)) {
            assertThat(files.map(p -> p.getFileName().toString()))
                    .containsExactlyInAnyOrder("summary.json", "summary.txt", "drone-1.csv", "drone-2.csv",
                            "tracks.kml", "plots");
        }
        assertThat(out.resolve("plots/distance.png")).isNotEmptyFile();
        assertThat(out.resolve("plots/speed.png")).isNotEmptyFile();
        assertThat(Files.readString(out.resolve("tracks.kml"))).contains("drone 1 flown", "drone 1 mission",
                "drone 2 flown", "drone 2 mission");
    }

    private static void assertSummaryJson(Path file, RunResult result) throws Exception {
        JsonNode root = new ObjectMapper().readTree(file.toFile());
        assertThat(root.get("scenario").asText()).isEqualTo("1-perpendicular");
        assertThat(root.get("backend").asText()).isEqualTo("emulated");
        assertThat(root.get("protocol").asText()).isEqualTo("none");
        assertThat(root.get("speedup").isNull()).as("virtual time has no pace").isTrue();
        assertThat(root.get("configuration").get("clock").asText()).isEqualTo("virtual");
        assertThat(root.get("seed").asLong()).isEqualTo(Flights.SEED);
        assertThat(root.get("outcome").asText()).isEqualTo("completed");
        assertThat(root.get("testDurationS").isNumber()).isTrue();
        assertThat(root.get("testDurationS").asDouble()).isCloseTo(result.testDurationS(), within(0.01));
        assertThat(root.get("minSeparationM").isNumber()).isTrue();
        assertThat(root.get("collisions").isArray()).isTrue();
        assertThat(root.get("collisions")).isEmpty();

        JsonNode drones = root.get("drones");
        assertThat(drones.isArray()).isTrue();
        assertThat(drones).hasSize(2);
        // Without a protocol every drone is in normal flight only.
        Set<String> states = Set.of("NORMAL");
        for (int i = 0; i < 2; i++) {
            JsonNode d = drones.get(i);
            DroneResult expected = result.drones().get(i);
            assertThat(d.get("id").asInt()).isEqualTo(i + 1);
            assertThat(d.get("speedMps").asDouble()).isEqualTo(10.0);
            assertThat(d.get("flightTimeS").asDouble()).isCloseTo(expected.flightTimeS(), within(0.01));
            assertThat(d.get("landed").isBoolean()).isTrue();
            assertThat(d.get("landed").asBoolean()).isTrue();
            assertThat(d.get("waypointsReached").asInt()).isEqualTo(2);
            JsonNode times = d.get("stateTimesS");
            List<String> keys = new ArrayList<>();
            times.fieldNames().forEachRemaining(keys::add);
            assertThat(keys).containsExactlyInAnyOrderElementsOf(states);
            times.forEach(t -> assertThat(t.isNumber()).isTrue());
        }
    }

    private static void assertTrack(Path csv) throws Exception {
        List<String> lines = Files.readAllLines(csv);
        assertThat(lines.get(0))
                .isEqualTo("timeS,lat,lon,relativeAltM,utmX,utmY,groundSpeedMps,headingDeg,mode,armed,vehicleTimeS");
        // telemetry at 10 Hz over some 250 s of boot, take-off and flight
        assertThat(lines).hasSizeGreaterThan(500);
        double previous = -1;
        double maxSpeed = 0;
        Set<String> modes = new java.util.HashSet<>();
        for (String line : lines.subList(1, lines.size())) {
            String[] f = line.split(",");
            assertThat(f).as(line).hasSize(11);
            double t = Double.parseDouble(f[0]);
            assertThat(t).as(line).isGreaterThanOrEqualTo(previous);
            previous = t;
            assertThat(Double.parseDouble(f[1])).as(line).isBetween(39.4, 39.5);
            assertThat(Double.parseDouble(f[2])).as(line).isBetween(-0.36, -0.33);
            maxSpeed = Math.max(maxSpeed, Double.parseDouble(f[6]));
            modes.add(f[8]);
        }
        assertThat(maxSpeed).isBetween(9.0, 10.5);
        assertThat(modes).contains("GUIDED", "AUTO");
    }
}
