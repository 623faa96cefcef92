package org.collisionsim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.awt.AWTEvent;
import java.awt.Toolkit;
import java.awt.event.AWTEventListener;
import java.awt.event.WindowEvent;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.finder.WindowFinder;
import org.assertj.swing.fixture.DialogFixture;
import org.assertj.swing.fixture.FrameFixture;
import org.assertj.swing.fixture.JFileChooserFixture;
import org.assertj.swing.fixture.JTextComponentFixture;
import org.assertj.swing.timing.Timeout;
import org.collisionsim.report.RunResult;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * Whole runs through the desktop on the built-in emulator, driven by AssertJ Swing as a user would: the dialogs,
 * the buttons, the results dialog and its Save, the collision dialog, and closing the window mid-test.
 */
@ResourceLock(GuiHarness.SCREEN)
@ResourceLock(GuiHarness.ONE_FLIGHT_AT_A_TIME)
class DesktopRunTest {

    private static final Timeout PHASE = Timeout.timeout(120, TimeUnit.SECONDS);

    @TempDir
    Path temp;

    @BeforeEach
    void display() {
        GuiHarness.assumeDisplay();
    }

    @Test
    void configureFlyAndSaveTheResultsLikeRun() throws Exception {
        try (GuiHarness h = new GuiHarness(temp)) {
            Robot robot = h.robot();
            new Desktop(h.context).launch(Path.of("missions/thesis/2-head-on"));

            DialogFixture config = WindowFinder.findDialog("config").withTimeout(60, TimeUnit.SECONDS).using(robot);
            GuiHarness.fill(config.textBox("speedup"), "fast");
            GuiHarness.awaitText(config.label("message"), "--speedup: not a number: 'fast'");
            config.button("ok").requireDisabled();
            GuiHarness.fill(config.textBox("speedup"), "15");
            GuiHarness.fill(config.textBox("tileUrl"), "");
            GuiHarness.awaitChecked(config);
            config.label("message").requireText(" ");
            config.comboBox("drones").requireSelection("2");
            GuiHarness.closeWith(config, "ok");

            DialogFixture protocol = WindowFinder.findDialog("protocol").withTimeout(60, TimeUnit.SECONDS)
                    .using(robot);
            GuiHarness.fill(protocol.textBox("protocol.beacon.periodMs"), "0");
            GuiHarness.awaitText(protocol.label("protocol.message"), "beacon.periodMs: must be in [1, 86400000], got 0");
            protocol.button("protocol.ok").requireDisabled();
            JTextComponentFixture period = protocol.textBox("protocol.beacon.periodMs");
            GuiHarness.clickUntil(protocol.button("protocol.reset"), "the defaults back", () -> "200".equals(
                    period.target().getText()));
            GuiHarness.closeWith(protocol, "protocol.ok");

            FrameFixture main = WindowFinder.findFrame("main").withTimeout(60, TimeUnit.SECONDS).using(robot);
            main.button("startTest").requireDisabled();
            main.button("exit").requireDisabled(); // the vehicles are booting
            main.button("takeOff").requireEnabled(PHASE);
            main.button("startTest").requireDisabled();
            GuiHarness.clickUntil(main.button("takeOff"), "take-off to begin",
                    () -> !main.button("takeOff").target().isEnabled());
            main.button("startTest").requireEnabled(PHASE);
            main.button("takeOff").requireDisabled();
            GuiHarness.clickUntil(main.button("startTest"), "the test to begin",
                    () -> !main.button("startTest").target().isEnabled());
            assertThat(main.textBox("log").text()).contains("phase: test in progress");

            DialogFixture progress = WindowFinder.findDialog("progress").withTimeout(60, TimeUnit.SECONDS)
                    .using(robot);
            assertThat(progress.table("progress.table").rowCount()).isEqualTo(2);

            DialogFixture results = WindowFinder.findDialog("results").withTimeout(120, TimeUnit.SECONDS)
                    .using(robot);
            assertThat(results.label("results.headline").text()).contains("2-head-on: completed, protocol thesis");
            assertThat(results.table("results.table").rowCount()).isEqualTo(2);
            Path out = temp.resolve("saved");
            Files.createDirectories(out);
            JFileChooserFixture chooser = GuiHarness.openChooser(results, "results.save");
            chooser.selectFile(out.toFile());
            GuiHarness.approve(chooser);
            GuiHarness.await("the results to be saved", Duration.ofSeconds(30),
                    () -> results.label("results.status").text().startsWith("saved to"));

            JsonNode summary = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
            assertThat(summary.get("outcome").asText()).isEqualTo("completed");
            assertThat(summary.get("protocol").asText()).isEqualTo("thesis");
            assertThat(summary.get("speedup").asDouble()).isEqualTo(15.0);
            assertThat(summary.get("drones")).hasSize(2);
            assertThat(summary.get("drones").get(0).get("risksSolved").asInt()).isPositive();
            for (String f : new String[] {"summary.txt", "drone-1.csv", "drone-2.csv", "tracks.kml",
                "plots/distance.png", "plots/speed.png"}) {
                assertThat(out.resolve(f)).isNotEmptyFile();
            }
            assertThat(Files.readString(out.resolve("summary.txt"))).contains("2-head-on", "completed");
            // the states the map showed, for the replay
            assertThat(Files.readString(out.resolve("protocol-states.csv"))).startsWith("timeS,drone,state\n")
                    .contains(",1,NORMAL", ",2,NORMAL", "STAND_STILL");

            GuiHarness.clickUntil(main.button("exit").requireEnabled(), "the desktop to exit",
                    () -> h.exited.getCount() == 0);
            // remembered for the next start
            assertThat(DesktopSettings.load(h.prefs).speedup()).isEqualTo("15");
        }
    }

    /** 2-head-on at speed-up 15 with the automatic tick and no background tiles, through the dialogs. */
    private static void launchAutomatic(GuiHarness h, boolean protocolOn) throws InterruptedException {
        Robot robot = h.robot();
        h.prefs.putBoolean("automatic", true);
        h.prefs.put("tileUrl", "");
        new Desktop(h.context).launch(Path.of("missions/thesis/2-head-on"));
        DialogFixture config = WindowFinder.findDialog("config").withTimeout(60, TimeUnit.SECONDS).using(robot);
        GuiHarness.fill(config.textBox("speedup"), "15");
        if (protocolOn) {
            GuiHarness.setSelected(config.checkBox("protocolOn"), true);
        } else {
            GuiHarness.setSelected(config.checkBox("protocolOn"), false);
        }
        GuiHarness.closeWith(config, "ok");
        if (protocolOn) {
            DialogFixture protocol = WindowFinder.findDialog("protocol").withTimeout(60, TimeUnit.SECONDS)
                    .using(robot);
            GuiHarness.closeWith(protocol, "protocol.ok");
        }
    }


    /**
     * One engine: what the desktop shows is what the command line measures. A watched automatic run of 2-head-on at
     * speed-up 15 gives the virtual run's flight times and separation to the millisecond (the automatic tick used
     * to press the buttons on the event thread, later in wall time, and so moved the take-off and the test start).
     */
    @Test
    void aWatchedAutomaticRunIsTheCommandLinesVirtualRun() throws Exception {
        RunResult virtual;
        try (GuiHarness h = new GuiHarness(temp)) {
            launchAutomatic(h, true);
            FrameFixture main = WindowFinder.findFrame("main").withTimeout(60, TimeUnit.SECONDS).using(h.robot());
            MainWindow window = (MainWindow) main.target();
            AtomicReference<RunResult> watched = new AtomicReference<>();
            GuiActionRunner.execute(() -> window.whenFinished(watched::set));
            GuiHarness.await("the watched run to end", Duration.ofSeconds(240), () -> watched.get() != null);
            RunResult r = watched.get();
            Path cli = temp.resolve("cli-virtual");
            Path values = GuiActionRunner.execute(window::runDir).resolve("protocol.properties"); // as the desktop set them
            assertThat(org.collisionsim.cli.Main.execute("run", "missions/thesis/2-head-on", "--protocol-config",
                    values.toString(), "--out", cli.toString())).isZero();
            virtual = new org.collisionsim.report.ReportWriter().read(cli.resolve("summary.json"));
            assertThat(r.outcome()).isEqualTo("completed");
            assertThat(r.pacing().requestedSpeedup()).isEqualTo(15);
            // summary.json keeps milliseconds: compare what it keeps
            assertThat(r.drones()).extracting(d -> Math.round(d.flightTimeS() * 1000))
                    .isEqualTo(virtual.drones().stream().map(d -> Math.round(d.flightTimeS() * 1000)).toList());
            assertThat(Math.round(r.minSeparationM() * 1000)).isEqualTo(Math.round(virtual.minSeparationM() * 1000));
            assertThat(r.drones()).extracting(d -> d.risksSolved())
                    .isEqualTo(virtual.drones().stream().map(d -> d.risksSolved()).toList());
            main.close();
            assertThat(h.exited.await(30, TimeUnit.SECONDS)).isTrue();
        }
    }

    @Test
    void aCollisionWithTheProtocolOffShowsTheCollisionDialog() throws Exception {
        try (GuiHarness h = new GuiHarness(temp)) {
            Robot robot = h.robot();
            launchAutomatic(h, false);

            DialogFixture collision = WindowFinder.findDialog("collision").withTimeout(150, TimeUnit.SECONDS)
                    .using(robot);
            assertThat(collision.optionPane().target().getMessage().toString())
                    .contains("Drones 1 and 2 collided", "the protocol was off", "Every drone lands");
            GuiHarness.clickUntil(collision.optionPane().okButton(), "the collision dialog to close",
                    () -> !collision.target().isShowing());

            DialogFixture results = WindowFinder.findDialog("results").withTimeout(120, TimeUnit.SECONDS)
                    .using(robot);
            assertThat(results.label("results.headline").text()).contains("collision", "protocol none",
                    "collision of drones 1 and 2");
            FrameFixture main = WindowFinder.findFrame("main").using(robot);
            assertThat(main.textBox("log").text()).contains("collision: Drones 1 and 2 collided");
            main.close();
            assertThat(h.exited.await(30, TimeUnit.SECONDS)).isTrue();
        }
    }

    @Test
    void closingTheWindowMidTestLandsEveryDroneAndStopsEveryVehicle() throws Exception {
        try (GuiHarness h = new GuiHarness(temp)) {
            Robot robot = h.robot();
            launchAutomatic(h, true);

            FrameFixture main = WindowFinder.findFrame("main").withTimeout(60, TimeUnit.SECONDS).using(robot);
            MainWindow window = (MainWindow) main.target();
            AtomicReference<RunResult> result = new AtomicReference<>();
            GuiActionRunner.execute(() -> window.whenFinished(result::set));
            GuiHarness.await("the test to be under way", Duration.ofSeconds(120), () -> GuiActionRunner.execute(
                    () -> window.lastSnapshot() != null && window.lastSnapshot().testTimeS() > 20));

            // the shutdown dialog closes by itself once every drone has landed, which at speed-up 15 can be over
            // before a finder polling a loaded machine sees it: its opening is recorded instead
            Set<String> opened = ConcurrentHashMap.newKeySet();
            AWTEventListener openings = e -> {
                if (e.getID() == WindowEvent.WINDOW_OPENED) {
                    opened.add(String.valueOf(((WindowEvent) e).getWindow().getName()));
                }
            };
            Toolkit.getDefaultToolkit().addAWTEventListener(openings, AWTEvent.WINDOW_EVENT_MASK);
            try {
                main.close();
                assertThat(h.exited.await(90, TimeUnit.SECONDS)).as("the window closed once the vehicles stopped")
                        .isTrue();
            } finally {
                Toolkit.getDefaultToolkit().removeAWTEventListener(openings);
            }
            assertThat(opened).as("windows opened after the close box").contains("shutdown");
            RunResult r = result.get();
            assertThat(r.outcome()).isEqualTo("interrupted");
            assertThat(r.abortReason()).isEqualTo("window closed");
            assertThat(r.drones()).allSatisfy(d -> assertThat(d.landed()).as("drone %d landed", d.id()).isTrue());
            assertThat(Thread.getAllStackTraces().keySet()).noneMatch(t -> t.getName().equals("experiment"));
        }
    }
}
