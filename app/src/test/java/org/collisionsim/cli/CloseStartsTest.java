package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.experiment.CloseStarts;
import org.collisionsim.geo.Geodesy;
import org.collisionsim.mission.ScenarioLoader;
import org.collisionsim.mission.ScenarioWriter;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * Drones that start within the collision distance collide before anything can act: such a scenario is refused in
 * one line naming the drones and the distance, or flown with a warning under --allow-close-starts.
 */
class CloseStartsTest {

    private static final GeoPoint HOME = new GeoPoint(39.48, -0.34, 20);

    @TempDir
    Path temp;

    /** Two drones flying north side by side, their starts {@code apartM} apart east-west. */
    private Path sideBySide(double apartM) throws IOException {
        GeoPoint other = offset(HOME, apartM, 0);
        Path folder = temp.resolve("side-by-side-" + apartM);
        new ScenarioWriter().write(folder, "side by side", "two starts " + apartM + " m apart", List.of(
                new ScenarioWriter.DronePath(List.of(HOME, offset(HOME, 0, 300)), 10, "left"),
                new ScenarioWriter.DronePath(List.of(other, offset(other, 0, 300)), 10, "right")));
        return folder;
    }

    private static GeoPoint offset(GeoPoint p, double eastM, double northM) {
        double lat = p.latDeg() + Math.toDegrees(northM / Geodesy.EARTH_RADIUS_M);
        double lon = p.lonDeg() + Math.toDegrees(eastM / (Geodesy.EARTH_RADIUS_M * Math.cos(Math.toRadians(p.latDeg()))));
        return new GeoPoint(lat, lon, p.altM());
    }

    @Test
    void noShippedScenarioStartsTwoDronesWithinTheCollisionDistance() throws Exception {
        try (Stream<Path> folders = Files.walk(Path.of("missions"), 2)) {
            for (Path f : folders.filter(p -> Files.isRegularFile(p.resolve("speeds.txt"))).toList()) {
                assertThat(CloseStarts.problem(new ScenarioLoader().load(f, 5, null), MediumConfig.defaults()))
                        .as("%s", f).isEmpty();
            }
        }
    }

    @Test
    void startsWithinTheRadiusAreNamedWithTheirDistance() throws Exception {
        assertThat(CloseStarts.problem(new ScenarioLoader().load(sideBySide(4.5), 5, null), MediumConfig.defaults()))
                .hasValue("drones 1 and 2 start 4.5 m apart, within the collision distance (collision.distanceM = 5 "
                        + "m): they collide before anything can act");
        assertThat(CloseStarts.problem(new ScenarioLoader().load(sideBySide(5.5), 5, null), MediumConfig.defaults()))
                .isEmpty();
    }

    @Test
    void runAndBatteryRefuseThemInOneLine() throws Exception {
        Path scenario = sideBySide(4.5);
        Path out = temp.resolve("out");
        Cli.Result run = Cli.execute("run", scenario.toString(), "--out", out.toString());
        assertThat(run.exit()).isEqualTo(2);
        assertThat(run.err().strip()).doesNotContain("\n").startsWith("collisionsim: " + scenario + ": drones 1 and 2 "
                + "start 4.5 m apart").endsWith("; move a start apart, or fly it anyway with --allow-close-starts");
        assertThat(out).doesNotExist();

        Cli.Result battery = Cli.execute("battery", temp.toString(), "--out", temp.resolve("battery").toString());
        assertThat(battery.exit()).isEqualTo(2);
        assertThat(battery.err()).contains("drones 1 and 2 start 4.5 m apart");
        assertThat(temp.resolve("battery")).doesNotExist();
    }

    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void allowedTheyFlyWithAWarning() throws Exception {
        Path out = temp.resolve("out");
        Cli.Result run = Cli.execute("run", sideBySide(4.5).toString(), "--allow-close-starts", "--protocol", "off",
                "--collisions", "record", "--out", out.toString());
        assertThat(run.err()).contains("warning: ").contains("drones 1 and 2 start 4.5 m apart")
                .contains("flown anyway (--allow-close-starts)");
        assertThat(out.resolve("summary.json")).isNotEmptyFile();
    }
}
