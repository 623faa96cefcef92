package org.collisionsim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.finder.WindowFinder;
import org.assertj.swing.fixture.DialogFixture;
import org.assertj.swing.fixture.FrameFixture;
import org.assertj.swing.fixture.JFileChooserFixture;
import org.assertj.swing.timing.Timeout;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.cli.Main;
import org.collisionsim.mission.ScenarioWriter;
import org.collisionsim.testkit.FakeDrone;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * Batteries through the desktop's battery window on the built-in emulator, driven by AssertJ Swing: a bad folder,
 * a real battery and its Save (then the saved folder against what {@code battery} writes), and Cancel.
 */
@ResourceLock(GuiHarness.SCREEN)
@ResourceLock(GuiHarness.ONE_FLIGHT_AT_A_TIME)
class BatteryWindowTest {

    private static final Duration BATTERY = Duration.ofSeconds(240);

    @TempDir
    Path temp;

    @BeforeEach
    void display() {
        GuiHarness.assumeDisplay();
    }

    @Test
    void aBatteryFromTheWindowShowsTheTableAndSavesTheFolderBatteryWrites() throws Exception {
        Path scenarios = scenarios("2-head-on");
        try (GuiHarness h = new GuiHarness(temp)) {
            Robot robot = h.robot();
            BatteryWindow.launch(h.context, temp.resolve("no-such-folder"));
            FrameFixture w = WindowFinder.findFrame("battery").withTimeout(60, TimeUnit.SECONDS).using(robot);
            GuiHarness.awaitText(w.label("battery.message"), temp.resolve("no-such-folder") + ": not a folder of scenarios");
            w.button("battery.start").requireDisabled();
            GuiHarness.fill(w.textBox("battery.runs"), "0");
            GuiHarness.fill(w.textBox("battery.folder"), scenarios.toString());
            GuiHarness.awaitText(w.label("battery.message"), "--runs: must be 1..100000, got 0");
            w.button("battery.start").requireDisabled();
            GuiHarness.fill(w.textBox("battery.runs"), "1");
            GuiHarness.fill(w.textBox("battery.seed"), "3");
            GuiHarness.fill(w.textBox("battery.jobs"), "2");
            GuiHarness.fill(w.textBox("battery.speedup"), "20");
            GuiHarness.fill(w.textBox("battery.link"), "80211a");
            start(w);

            BatteryWindow window = (BatteryWindow) w.target();
            // on virtual time this battery lasts about a second: the runs under way are shown by the cancel test
            awaitEnd(window);
            assertThat(w.progressBar("battery.progress").target().getValue()).isEqualTo(2);
            assertThat(w.label("battery.summary").text()).isEqualTo("2 of 2 runs have results");
            String[][] table = w.table("battery.table.0").contents();
            assertThat(table).hasNumberOfRows(2);
            assertThat(table[0][0]).isEqualTo("2-head-on");
            assertThat(table[0][11]).startsWith("completed, collision w/o");
            assertThat(w.button("battery.cancel").target().isEnabled()).isFalse();

            Path saved = Files.createDirectories(temp.resolve("saved"));
            JFileChooserFixture chooser = GuiHarness.openChooser(w, "battery.save");
            chooser.selectFile(saved.toFile());
            GuiHarness.approve(chooser);
            GuiHarness.await("the battery to be saved", Duration.ofSeconds(30),
                    () -> w.label("battery.status").text().equals("saved to " + saved));

            // the battery folder `battery` writes, and the table is battery.txt's
            String txt = Files.readString(saved.resolve("battery.txt"));
            List<String> lines = txt.lines().map(l -> l.strip().replaceAll(" +", " ")).toList();
            assertThat(lines.get(0)).isEqualTo("scenario drone normal avoiding total w/ total w/o delta min sep h sep "
                    + "v sep w/o sep outcome");
            for (String[] row : table) {
                assertThat(lines).contains(String.join(" ", row));
            }
            JsonNode json = new ObjectMapper().readTree(saved.resolve("battery.json").toFile());
            assertThat(json.get("missing")).isEmpty();
            JsonNode pair = json.get("scenarios").get(0).get("seeds").get(0);
            assertThat(pair.get("seed").asLong()).isEqualTo(3);
            assertThat(pair.get("withAvoidance").get("outcome").asText()).isEqualTo("completed");
            assertThat(pair.get("withoutAvoidance").get("protocol").asText()).isEqualTo("none");
            assertThat(pair.get("deltaS").get("1").asDouble()).isPositive();
            JsonNode plan = new ObjectMapper().readTree(saved.resolve("plan.json").toFile());
            assertThat(plan.get("speedup").asDouble()).isEqualTo(20.0);
            assertThat(plan.get("runs")).hasSize(2);
            assertThat(saved.resolve("protocol.properties")).content().contains("beacon.periodMs = 200");
            assertThat(Files.readAllLines(saved.resolve("battery.log"))).hasSize(2);
            for (String run : new String[] {"with-avoidance", "without-avoidance"}) {
                Path dir = saved.resolve("2-head-on").resolve(run);
                for (String f : new String[] {"summary.json", "summary.txt", "drone-1.csv", "drone-2.csv", "run.log",
                    "tracks.kml", "plots/speed.png"}) {
                    assertThat(dir.resolve(f)).isNotEmptyFile();
                }
                assertThat(dir.resolve("run.log")).content().contains("phase: test in progress");
            }

            GuiHarness.closeWith(w, "battery.close");
            assertThat(h.exited.await(30, TimeUnit.SECONDS)).isTrue();
            GuiHarness.await("the temporary battery folder to be deleted", Duration.ofSeconds(30),
                    () -> !Files.exists(window.batteryDir()));
        }
    }

    @Test
    void cancelStopsTheRunUnderWayAndShowsWhatFinished() throws Exception {
        Path scenarios = scenarios("1-perpendicular");
        longFlight(scenarios);
        try (GuiHarness h = new GuiHarness(temp)) {
            FrameFixture w = started(h, scenarios, 1);
            BatteryWindow window = (BatteryWindow) w.target();

            // the first scenario's pair done, the next run in its test: Cancel (its three hours of flight cannot end
            // before the click, however fast the engine)
            GuiHarness.await("the third run's test", BATTERY, () -> w.label("battery.running").text()
                    .contains("#2 long-flight seed 1 with avoidance (test in progress)"));
            assertThat(w.label("battery.timeLeft").text()).containsPattern("time left: about \\d");
            GuiHarness.clickUntil(w.button("battery.cancel"), "the battery to stop",
                    () -> w.label("battery.status").target().getText().startsWith("stopping"));
            awaitEnd(window);

            assertThat(w.label("battery.summary").text())
                    .isEqualTo("2 of 4 runs have results (the battery was cancelled); the others are listed in "
                            + "battery.txt and can be flown later with battery-resume on the saved folder");
            assertThat(w.label("battery.timeLeft").text()).isEqualTo("stopped (cancelled)");
            String[][] table = w.table("battery.table.0").contents();
            assertThat(table).hasNumberOfRows(2);
            assertThat(table[0][0]).isEqualTo("1-perpendicular");
            // the run under way landed and stopped its vehicles; it and the run not started have no results
            Path dir = window.batteryDir();
            Path stopped = dir.resolve("long-flight/with-avoidance");
            assertThat(stopped.resolve("run.log")).content().contains("phase: shutting down");
            assertThat(stopped.resolve("summary.json")).doesNotExist();
            assertThat(dir.resolve("long-flight/without-avoidance")).doesNotExist();
            assertThat(dir.resolve("battery.log")).content().contains("#2 long-flight seed 1 with avoidance: FAILED",
                    "stopped (cancelled)");
            assertThat(dir.resolve("battery.txt")).content().contains("2 runs of the plan have no results yet");

            w.close();
            assertThat(h.exited.await(30, TimeUnit.SECONDS)).isTrue();
        }
    }

    @Test
    void closingTheWindowMidBatteryStopsItAndClosesOnceTheVehiclesHaveStopped() throws Exception {
        Path scenarios = longFlight(temp.resolve("scenarios")); // three hours: it cannot end before the close
        try (GuiHarness h = new GuiHarness(temp)) {
            FrameFixture w = started(h, scenarios, 2);
            BatteryWindow window = (BatteryWindow) w.target();
            GuiHarness.await("both runs in their test", BATTERY, () -> w.label("battery.running").text()
                    .split("test in progress", -1).length == 3);

            w.close();
            assertThat(h.exited.await(90, TimeUnit.SECONDS)).as("closed once the runs had stopped").isTrue();
            assertThat(window.batteryRunning()).isFalse();
            assertThat(GuiActionRunner.execute(window::isDisplayable)).isFalse();
            GuiHarness.await("the temporary battery folder to be deleted", Duration.ofSeconds(30),
                    () -> !Files.exists(window.batteryDir()));
        }
    }

    @Test
    void theConfigurationsBatteryButtonOpensTheBatteryWindow() throws Exception {
        try (GuiHarness h = new GuiHarness(temp)) {
            Robot robot = h.robot();
            new Desktop(h.context).launch(Path.of("missions/thesis/2-head-on"));
            DialogFixture config = WindowFinder.findDialog("config").withTimeout(60, TimeUnit.SECONDS).using(robot);
            GuiHarness.closeWith(config, "battery");
            FrameFixture w = WindowFinder.findFrame("battery").withTimeout(60, TimeUnit.SECONDS).using(robot);
            w.label("battery.vehicles").requireText("built-in emulator");
            GuiHarness.fill(w.textBox("battery.folder"), "missions/thesis/2-head-on/speeds.txt");
            GuiHarness.awaitText(w.label("battery.message"), "missions/thesis/2-head-on/speeds.txt: not a folder of scenarios");
            w.button("battery.start").requireDisabled();
            GuiHarness.fill(w.textBox("battery.folder"), "missions/thesis");
            w.button("battery.start").requireEnabled(Timeout.timeout(20, TimeUnit.SECONDS));
            GuiHarness.closeWith(w, "battery.close");
            assertThat(h.exited.await(30, TimeUnit.SECONDS)).isTrue();
            assertThat(h.prefs.get("battery.folder", null)).as("remembered only when a battery starts").isNull();
        }
    }

    @Test
    void guiBatteryWithAFolderThatIsNoneIsOneLine() {
        StringWriter err = new StringWriter();
        int exit = Main.execute(new PrintWriter(new StringWriter(), true), new PrintWriter(err, true), "gui",
                "--battery", temp.resolve("nope").toString());
        assertThat(exit).isEqualTo(2);
        assertThat(err.toString().lines().toList()).containsExactly("collisionsim: " + temp.resolve("nope")
                + ": not a folder of scenarios");
    }

    /** The battery window on these scenarios, one seed at speed-up 20, {@code jobs} at once, started. */
    private static FrameFixture started(GuiHarness h, Path scenarios, int jobs) throws InterruptedException {
        h.prefs.put("battery.jobs", Integer.toString(jobs));
        h.prefs.put("battery.speedup", "20");
        h.prefs.put("battery.runs", "1");
        Robot robot = h.robot();
        BatteryWindow.launch(h.context, scenarios);
        FrameFixture w = WindowFinder.findFrame("battery").withTimeout(60, TimeUnit.SECONDS).using(robot);
        start(w);
        return w;
    }

    /** Start, once its check passed: the form's fields lock while the battery runs. */
    private static void start(FrameFixture w) throws InterruptedException {
        w.button("battery.start").requireEnabled(Timeout.timeout(60, TimeUnit.SECONDS));
        GuiHarness.clickUntil(w.button("battery.start"), "the battery to start",
                () -> !w.textBox("battery.runs").target().isEnabled());
    }

    /**
     * Writes into {@code dir} the scenario "long-flight": two drones 100 m apart flying 100 km side by side at
     * 10 m/s, three hours on virtual time, which no engine flies before a test's click lands. Returns {@code dir}.
     */
    private static Path longFlight(Path dir) throws Exception {
        GeoPoint a = new GeoPoint(39.48, -0.34, 0);
        GeoPoint b = FakeDrone.offset(a, 0, 100, 0);
        new ScenarioWriter().write(dir.resolve("long-flight"), "long-flight", "a 100 km survey, for a battery to be "
                + "stopped in", List.of(new ScenarioWriter.DronePath(List.of(a, FakeDrone.offset(a, 100_000, 0, 0)), 10,
                "east"), new ScenarioWriter.DronePath(List.of(b, FakeDrone.offset(b, 100_000, 0, 0)), 10, "east")));
        return dir;
    }

    /** A folder holding copies of these thesis scenarios. */
    private Path scenarios(String... names) throws Exception {
        Path dir = temp.resolve("scenarios");
        for (String n : names) {
            Folders.copy(Path.of("missions/thesis").resolve(n), dir.resolve(n));
        }
        return dir;
    }

    private static void awaitEnd(BatteryWindow window) throws InterruptedException {
        GuiHarness.await("the battery to end", BATTERY, () -> GuiActionRunner.execute(
                () -> window.batteryDir() != null && !window.batteryRunning()));
    }

}
