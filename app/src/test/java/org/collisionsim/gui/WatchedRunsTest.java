package org.collisionsim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicReference;
import org.assertj.swing.edt.GuiActionRunner;
import org.collisionsim.CpuHogs;
import org.collisionsim.cli.Main;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.ReportWriter;
import org.collisionsim.report.RunResult;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * The one-engine issue's desktop proof, beside two busy-looping processes pinned to the cores: twelve watched runs
 * (2-head-on, 4-compass and sweep-d8-s032, each at 5×, 10×, 20× and 40×) through the desktop's main window with the
 * automatic tick, none aborted, each with the command line's virtual run's flight times, separation and risks.
 * About seven minutes, so not in the default suite:
 * {@code ./mvnw -B test -Dsurefire.excludedGroups= -Dgroups=soak -Dtest=WatchedRunsTest} under a display.
 */
@Tag("soak")
@ResourceLock(GuiHarness.SCREEN)
@ResourceLock(GuiHarness.ONE_FLIGHT_AT_A_TIME)
class WatchedRunsTest {

    private static final List<String> SCENARIOS = List.of("missions/thesis/2-head-on", "missions/multi/4-compass",
            "missions/multi/sweep-d8-s032");
    private static final List<String> SPEEDUPS = List.of("5", "10", "20", "40");

    @TempDir
    Path temp;

    @BeforeEach
    void display() {
        GuiHarness.assumeDisplay();
    }

    @Test
    void twelveWatchedRunsUnderTwoCpuHogsAreTheVirtualRuns() throws Exception {
        List<String> report = new ArrayList<>();
        for (String scenario : SCENARIOS) {
            Path cli = temp.resolve("cli-" + Path.of(scenario).getFileName());
            assertThat(Main.execute("run", scenario, "--out", cli.toString())).isZero();
            RunResult virtual = new ReportWriter().read(cli.resolve("summary.json"));
            String drones = Integer.toString(virtual.drones().size());
            try (CpuHogs hogs = new CpuHogs(2)) {
                for (String speedup : SPEEDUPS) {
                    RunResult watched = watch(scenario, drones, speedup);
                    report.add(String.format(Locale.ROOT, "%s at %s×: %s, achieved %.2f×, events up to %.2f s late",
                            scenario, speedup, watched.outcome(), watched.pacing().achievedSpeedup(),
                            watched.pacing().maxLagWallS()));
                    assertThat(watched.outcome()).as(report::toString).isEqualTo(virtual.outcome());
                    assertThat(millis(watched)).as(scenario + " at " + speedup).isEqualTo(millis(virtual));
                    assertThat(Math.round(watched.minSeparationM() * 1000))
                            .isEqualTo(Math.round(virtual.minSeparationM() * 1000));
                    assertThat(watched.drones()).extracting(DroneResult::risksSolved)
                            .isEqualTo(virtual.drones().stream().map(DroneResult::risksSolved).toList());
                }
            }
        }
        report.forEach(System.out::println);
    }

    private RunResult watch(String scenario, String drones, String speedup) throws Exception {
        try (GuiHarness h = new GuiHarness(temp.resolve("desktop-" + report(scenario, speedup)))) {
            DesktopSettings settings = DesktopSettings.defaults().withScenarioFolder(scenario).withDrones(drones)
                    .withSpeedup(speedup).withAutomatic(true);
            SettingsCheck.Checked checked = new SettingsCheck(h.context.env(), h.context.plugins()).check(settings);
            AtomicReference<RunResult> result = new AtomicReference<>();
            MainWindow window = GuiActionRunner.execute(() -> {
                MainWindow w = new MainWindow(h.context, settings, checked, checked.protocol());
                w.setSize(1280, 860);
                w.whenFinished(result::set);
                w.setVisible(true);
                w.start();
                return w;
            });
            GuiHarness.await(scenario + " at " + speedup + "×", Duration.ofMinutes(4), () -> result.get() != null
                    && GuiActionRunner.execute(() -> window.resultsDialog() != null)); // the run's end handled too
            GuiActionRunner.execute(window::dispose);
            return result.get();
        }
    }

    private static String report(String scenario, String speedup) {
        return Path.of(scenario).getFileName() + "-" + speedup;
    }

    /** Flight times as summary.json keeps them (milliseconds). */
    private static List<Long> millis(RunResult r) {
        return r.drones().stream().map(d -> Math.round(d.flightTimeS() * 1000)).toList();
    }
}
