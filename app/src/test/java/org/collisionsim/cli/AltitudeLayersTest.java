package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assumptions.assumeThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * Chapter 2's plug-in (examples/altitude-layers, docs/protocols.md) flown by the simulator on the emulator: the
 * head-on pair and the four converging drones pass with no collision, each lower id in its own layer above the
 * higher ones, and every drone ends back at its mission's altitude; a run repeats to the byte; a battery against no
 * protocol reports every drone's Δt.
 *
 * <p>{@code changeAltitude} climbs with velocity targets in GUIDED (SET_POSITION_TARGET_LOCAL_NED): on an emulator
 * that ignores them the drone stops instead of climbing and these flights collide.
 */
class AltitudeLayersTest {

    static final Path PROJECT = Path.of("examples", "altitude-layers");
    static final Path JAR = PROJECT.resolve("target/altitude-layers-1.0.jar");
    /** The defaults, and the engine's 3 m half-height for vertical studies. */
    static final Path LAYERS = PROJECT.resolve("layers.properties");
    /** Four converging drones: counted from 200 m (chapter 2 says why). */
    static final Path CONVERGING = PROJECT.resolve("converging.properties");
    /** The missions fly at the simulator's minimum altitude (--min-altitude, 5 m), layer 0. */
    private static final double MISSION_M = 5;
    private static final double SPACING_M = 5;

    @TempDir
    Path temp;

    @BeforeEach
    void theExamplesJar() {
        // the build of the whole project makes it (examples/altitude-layers comes before app); `-pl app` alone does not
        assumeThat(JAR).as("the example's jar (./mvnw verify from the top folder builds it)").isRegularFile();
    }

    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void theHeadOnPairPassesOneLayerApartAndRepeatsToTheByte() throws Exception {
        Path out = temp.resolve("head-on");
        JsonNode summary = fly("missions/thesis/2-head-on", LAYERS, out);
        assertLayered(summary, out, Map.of(1, 1, 2, 0));

        Path again = temp.resolve("head-on-again");
        fly("missions/thesis/2-head-on", LAYERS, again);
        for (String file : List.of("summary.json", "summary.txt", "drone-1.csv", "drone-2.csv")) {
            assertThat(again.resolve(file)).as(file).hasSameBinaryContentAs(out.resolve(file));
        }
    }

    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void fourConvergingDronesPassInFourLayers() throws Exception {
        Path out = temp.resolve("compass");
        JsonNode summary = fly("missions/multi/4-compass", CONVERGING, out);
        assertLayered(summary, out, Map.of(1, 3, 2, 2, 3, 1, 4, 0));
    }

    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void aBatteryAgainstNoProtocolReportsEveryDronesDelta() throws Exception {
        Path scenarios = temp.resolve("layers-scenarios");
        Cli.copyScenario(Path.of("missions/thesis/2-head-on"), scenarios);
        Cli.copyScenario(Path.of("missions/multi/4-compass"), scenarios);
        Path out = temp.resolve("battery");
        Tutorials.Out r = Tutorials.run("battery", scenarios.toString(), "--protocol", "altitude-layers",
                "--protocol-jar", JAR.toString(), "--protocol-config", CONVERGING.toString(), "--out", out.toString());
        assertThat(r.exit()).as(r.err()).isZero();

        JsonNode scenario = new ObjectMapper().readTree(out.resolve("battery.json").toFile()).get("scenarios");
        assertThat(scenario).hasSize(2);
        for (JsonNode s : scenario) {
            JsonNode seed = s.get("seeds").get(0);
            JsonNode with = seed.get("withAvoidance");
            assertThat(with.get("outcome").asText()).as(s.get("name").asText()).isEqualTo("completed");
            assertThat(with.get("collisions")).isEmpty();
            // without it they meet: the layers are what kept them apart
            assertThat(seed.get("withoutAvoidance").get("collisions")).isNotEmpty();
            for (JsonNode d : with.get("drones")) {
                double delta = seed.get("deltaS").get(d.get("id").asText()).asDouble();
                // a climb and a descent within the mission cost seconds, not the minutes a stop costs
                assertThat(delta).as(s.get("name").asText() + " drone " + d.get("id")).isBetween(-5.0, 20.0);
            }
        }
        assertThat(Files.readAllLines(out.resolve("battery.txt")))
                .filteredOn(l -> l.startsWith("4-compass ")).hasSize(4);
    }

    /** Flies a scenario with the plug-in, asserting it completed; its summary.json. */
    static JsonNode fly(String scenario, Path config, Path out) throws IOException {
        Tutorials.Out r = Tutorials.run("run", scenario, "--protocol", "altitude-layers", "--protocol-jar",
                JAR.toString(), "--protocol-config", config.toString(), "--out", out.toString());
        assertThat(r.exit()).as(r.out() + r.err()).isZero();
        return new ObjectMapper().readTree(out.resolve("summary.json").toFile());
    }

    /**
     * No collision; the drones that met came no closer vertically than the 3 m half-height; each drone reached the
     * layer it was expected to, really flew up to it, and ended back at its mission's altitude.
     */
    private static void assertLayered(JsonNode summary, Path out, Map<Integer, Integer> layers) throws IOException {
        assertThat(summary.get("outcome").asText()).isEqualTo("completed");
        assertThat(summary.get("collisions")).isEmpty();
        assertThat(summary.get("configuration").get("collision.altitudeM").asDouble()).isEqualTo(3.0);
        // the routes cross: the drones did come within the 5 m radius of each other, one above the other
        assertThat(summary.get("minVerticalSeparationM").isNumber()).as("the drones' paths crossed").isTrue();
        assertThat(summary.get("minVerticalSeparationM").asDouble()).isGreaterThanOrEqualTo(3.0);
        for (JsonNode d : summary.get("drones")) {
            int id = d.get("id").asInt();
            int layer = layers.get(id);
            assertThat(d.get("measures").get("maxLayer").asDouble()).as("drone %d's layer", id).isEqualTo(layer);
            assertThat(d.get("measures").get("backAtMissionAltitude").asDouble()).as("drone %d back", id)
                    .isEqualTo(1.0);
            double highest = highestAltitudeM(out.resolve("drone-" + id + ".csv"));
            assertThat(highest).as("drone %d's highest altitude", id)
                    .isBetween(MISSION_M + layer * SPACING_M - 1, MISSION_M + layer * SPACING_M + 1.5);
        }
    }

    /** The highest altitude above home a drone's CSV records. */
    private static double highestAltitudeM(Path csv) throws IOException {
        List<String> lines = Files.readAllLines(csv);
        int column = List.of(lines.get(0).split(",")).indexOf("relativeAltM");
        return lines.stream().skip(1).mapToDouble(l -> Double.parseDouble(l.split(",")[column])).max().orElseThrow();
    }
}
