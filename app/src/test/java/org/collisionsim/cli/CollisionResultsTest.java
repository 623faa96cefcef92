package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Collectors;
import org.collisionsim.avoidance.MediumConfig;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * A collision in the results of a protocol other than the thesis': its horizontal and vertical separations, how
 * close the collision volumes came each way, and the engine's collision keys it ran with, in summary.json and
 * summary.txt; from those keys the run's collision check can be set up again.
 */
class CollisionResultsTest {

    @TempDir
    Path temp;

    @ParameterizedTest
    @ValueSource(strings = {"none", "dtn"}) // neither avoids collisions: recorded, they are no failure (exit 0)
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void aHeadOnCollisionIsRecordedBothWaysWithTheCollisionKeysUsed(String protocol) throws Exception {
        // a researcher's half-height for vertical separation; the period catches the 20 m/s pass (Cli)
        Path config = temp.resolve("collision.properties");
        Files.writeString(config, "collision.checkPeriodMs = 100\ncollision.altitudeM = 3\n");
        Path out = temp.resolve("out");

        Cli.Result r = Cli.execute("run", Cli.THESIS.resolve("2-head-on").toString(), "--protocol", protocol,
                "--collisions", "record", "--protocol-config", config.toString(), "--out", out.toString());

        assertThat(r.exit()).as(r.err()).isZero();
        JsonNode summary = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        assertThat(summary.get("outcome").asText()).isEqualTo("completed");
        assertThat(summary.get("collisions")).hasSize(1);
        JsonNode c = summary.get("collisions").get(0);
        double horizontalM = c.get("horizontalM").asDouble();
        double verticalM = c.get("verticalM").asDouble();
        assertThat(horizontalM).isLessThan(5.0);
        assertThat(verticalM).isLessThan(3.0);
        assertThat(c.get("distanceM").asDouble()).isCloseTo(Math.hypot(horizontalM, verticalM), within(0.002));
        // the pass was a collision, so the volumes overlapped both ways
        assertThat(summary.get("minHorizontalSeparationM").asDouble()).isLessThanOrEqualTo(horizontalM);
        assertThat(summary.get("minVerticalSeparationM").asDouble()).isLessThan(3.0);
        assertThat(summary.get("minSeparationM").asDouble()).isLessThanOrEqualTo(c.get("distanceM").asDouble());

        JsonNode cfg = summary.get("configuration");
        assertThat(cfg.get("collision.checkPeriodMs").asText()).isEqualTo("100");
        assertThat(cfg.get("collision.distanceM").asText()).isEqualTo("5.0");
        assertThat(cfg.get("collision.altitudeM").asText()).isEqualTo("3.0");
        String text = Files.readString(out.resolve("summary.txt"));
        assertThat(text).containsPattern(
                        "COLLISION between drones 1 and 2 at \\d:\\d\\d \\(\\d+\\.\\d s\\): \\d\\.\\d m apart horizontally, "
                                + "\\d\\.\\d m vertically")
                .contains("  horizontal: ", "  vertical: ", "collision.checkPeriodMs = 100", "collision.distanceM = 5.0",
                        "collision.altitudeM = 3.0");

        // the recorded keys, as a file, set the check up as the run had it
        Path again = temp.resolve("again.properties");
        Files.writeString(again, cfg.properties().stream().filter(e -> e.getKey().startsWith("collision."))
                .map(e -> e.getKey() + " = " + e.getValue().asText() + "\n").collect(Collectors.joining()));
        assertThat(MediumConfig.load(again)).isEqualTo(MediumConfig.load(config));
    }
}
