package org.collisionsim.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.finder.WindowFinder;
import org.assertj.swing.fixture.DialogFixture;
import org.assertj.swing.fixture.FrameFixture;
import org.assertj.swing.fixture.JButtonFixture;
import org.assertj.swing.fixture.JFileChooserFixture;
import org.assertj.swing.timing.Timeout;
import org.collisionsim.experiment.ExperimentListener;
import org.collisionsim.experiment.Runner;
import org.collisionsim.api.InputException;
import org.collisionsim.report.RunResult;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * The replay of a results folder written by a real run (2-head-on with the protocol off, which collides): the
 * slider, play and pause, the collision mark once it happened and gone again before, state colours from the flight
 * modes; a folder that is not a results folder is one line, from the command's entry and from the dialog.
 */
@ResourceLock(GuiHarness.SCREEN)
@ResourceLock(GuiHarness.ONE_FLIGHT_AT_A_TIME)
class ReplayTest {

    @TempDir
    static Path flown;
    static Path results;
    static RunResult run;

    @TempDir
    Path temp;

    @BeforeAll
    static void flyACollision() throws Exception {
        GuiHarness.assumeDisplay();
        DesktopSettings s = new DesktopSettings("emulated", "", "", "missions/thesis/2-head-on", List.of(), "", "2",
                "127.0.0.1", "0", "100", "1", false, "80211a", "100", "5", "20", "1", "",
                Map.of("collision.checkPeriodMs", "100"), true, "thesis");
        SettingsCheck.Checked checked = new SettingsCheck(Map.of()).check(s);
        results = Files.createDirectories(flown.resolve("2-head-on-off"));
        run = new Runner().run(checked.spec(checked.protocol(), Path.of("config"), results), ExperimentListener.SILENT);
        assertThat(run.collisions()).as("2-head-on without the protocol collides").isNotEmpty();
    }

    @Test
    void replaysTheTracksWithTheSliderPlayPauseAndTheCollisionMark() throws Exception {
        try (GuiHarness h = new GuiHarness(temp)) {
            Robot robot = h.robot();
            h.prefs.put("tileUrl", "");
            new Desktop(h.context).replay(results);

            FrameFixture frame = WindowFinder.findFrame("replay").withTimeout(60, TimeUnit.SECONDS).using(robot);
            ReplayWindow replay = (ReplayWindow) frame.target();
            assertThat(frame.label("replay.headline").text()).contains("2-head-on", "collision", "protocol none",
                    "2 drones", "1 collision(s)", "colours: flight modes");
            double end = GuiActionRunner.execute(replay::endS);
            assertThat(end).isGreaterThan(20);
            assertThat(GuiActionRunner.execute(() -> replay.map().collisionMarkCount())).isZero();

            GuiHarness.choose(frame.comboBox("replay.speed"), "50×");
            JButtonFixture play = frame.button("replay.play").requireText("Play");
            GuiHarness.clickUntil(play, "the replay to play", () -> "Pause".equals(play.target().getText()));
            double before = GuiActionRunner.execute(replay::shownS);
            GuiHarness.await("the replay to move on", Duration.ofSeconds(20),
                    () -> GuiActionRunner.execute(replay::shownS) > before + 5);
            GuiHarness.clickUntil(play, "the replay to pause", () -> "Play".equals(play.target().getText()));
            double paused = GuiActionRunner.execute(replay::shownS);
            assertThat(GuiActionRunner.execute(replay::isPlaying)).isFalse();
            // a second at 50×: a replay still playing would have moved on by far more than a tick
            GuiHarness.pollFor(Duration.ofSeconds(1), () -> GuiActionRunner.execute(replay::shownS) != paused);
            assertThat(GuiActionRunner.execute(replay::shownS)).as("paused").isEqualTo(paused);

            // in the middle of the test, before they met: both fly their missions
            double collisionAt = firstAuto() + run.collisions().get(0).timeS();
            GuiActionRunner.execute(() -> replay.seek(collisionAt - 5));
            assertThat(GuiActionRunner.execute(() -> replay.map().drawnStates()))
                    .containsOnlyKeys(1, 2).containsValue(ReplayWindow.MISSION);
            assertThat(GuiActionRunner.execute(() -> replay.map().collisionMarkCount())).isZero();

            frame.slider("replay.slider").slideToMaximum();
            GuiHarness.await("the collision mark", Duration.ofSeconds(10),
                    () -> GuiActionRunner.execute(() -> replay.map().collisionMarkCount()) == 1);
            // every drone lands after a collision (the run's policy)
            assertThat(GuiActionRunner.execute(() -> replay.map().drawnStates()).values())
                    .containsOnly(ReplayWindow.LANDING);
            String[] shown = frame.label("replay.time").text().split(" / ");
            assertThat(shown[1]).isEqualTo(shown[0] + " s"); // at the end

            frame.slider("replay.slider").slideToMinimum();
            GuiHarness.await("the mark gone when back before the collision", Duration.ofSeconds(10),
                    () -> GuiActionRunner.execute(() -> replay.map().collisionMarkCount()) == 0);
            frame.close();
            assertThat(h.exited.await(20, TimeUnit.SECONDS)).as("closing the replay ends `gui --replay`").isTrue();
        }
    }

    @Test
    void aFolderThatIsNoResultsFolderIsOneLine() throws Exception {
        try (GuiHarness h = new GuiHarness(temp)) {
            Path empty = Files.createDirectories(temp.resolve("empty"));
            assertThatThrownBy(() -> new Desktop(h.context).replay(empty)).isInstanceOf(InputException.class)
                    .hasMessage(empty + ": not a results folder (no summary.json; `run` and the desktop's Save "
                            + "write one)");
            Path broken = temp.resolve("broken");
            Folders.copy(results, broken);
            List<String> lines = Files.readAllLines(broken.resolve("drone-2.csv"));
            lines.set(2, lines.get(2).replaceFirst(",[^,]*,", ",north,"));
            Files.write(broken.resolve("drone-2.csv"), lines);
            assertThatThrownBy(() -> new Desktop(h.context).replay(broken)).isInstanceOf(InputException.class)
                    .hasMessage(broken.resolve("drone-2.csv") + ":3: not a number: For input string: \"north\"");

            // from the configuration dialog: the line under the form
            Robot robot = h.robot();
            new Desktop(h.context).launch(null);
            DialogFixture config = WindowFinder.findDialog("config").withTimeout(60, TimeUnit.SECONDS).using(robot);
            JFileChooserFixture chooser = GuiHarness.openChooser(config, "replay");
            chooser.selectFile(empty.toFile());
            GuiHarness.approve(chooser);
            GuiHarness.await("the dialog's line", Duration.ofSeconds(20), () -> config.label("message").text()
                    .endsWith("not a results folder (no summary.json; `run` and the desktop's Save write one)"));
            GuiHarness.closeWith(config, "cancel");
            assertThat(h.exited.await(20, TimeUnit.SECONDS)).isTrue();
        }
    }

    @Test
    void aFolderSavedByTheDesktopReplaysTheProtocolStatesItShowed() throws Exception {
        try (GuiHarness h = new GuiHarness(temp)) {
            Robot robot = h.robot();
            h.prefs.put("tileUrl", "");
            Path saved = temp.resolve("saved");
            Folders.copy(results, saved);
            double collisionAt = firstAuto() + run.collisions().get(0).timeS();
            Files.writeString(saved.resolve("protocol-states.csv"), String.format(java.util.Locale.ROOT,
                    "timeS,drone,state%n%.3f,1,NORMAL%n%.3f,2,NORMAL%n%.3f,1,STAND_STILL%n", firstAuto(),
                    firstAuto(), collisionAt - 10));
            new Desktop(h.context).replay(saved);
            FrameFixture frame = WindowFinder.findFrame("replay").withTimeout(60, TimeUnit.SECONDS).using(robot);
            ReplayWindow replay = (ReplayWindow) frame.target();
            assertThat(frame.label("replay.headline").text()).contains("colours: protocol states");
            GuiActionRunner.execute(() -> replay.seek(collisionAt - 15));
            assertThat(GuiActionRunner.execute(() -> replay.map().drawnStates()))
                    .containsEntry(1, "NORMAL").containsEntry(2, "NORMAL");
            GuiActionRunner.execute(() -> replay.seek(collisionAt - 5));
            assertThat(GuiActionRunner.execute(() -> replay.map().drawnStates()))
                    .containsEntry(1, "STAND_STILL").containsEntry(2, "NORMAL");
            frame.close();
            assertThat(h.exited.await(20, TimeUnit.SECONDS)).isTrue();
        }
    }

    /** The run's clock when the test started: the first AUTO report, as the replay times collisions. */
    private static double firstAuto() {
        return run.drones().stream().flatMap(d -> d.track().stream()).filter(t -> "AUTO".equals(t.mode()))
                .mapToDouble(t -> t.timeS()).min().orElseThrow();
    }
}
