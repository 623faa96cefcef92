package org.collisionsim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import javax.swing.SwingUtilities;
import org.assertj.swing.edt.GuiActionRunner;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.geo.Utm;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.experiment.VehicleOptions;
import org.collisionsim.link.FixedRange;
import org.collisionsim.mission.Mission;
import org.collisionsim.mission.MissionItem;
import org.collisionsim.mission.Scenario;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.Isolated;

/**
 * The event thread during a 100-drone emulated run (real time) with the protocol on, the map and the progress dialog open:
 * it is busy less than half of the time, and a paint of the map takes under 20 ms of CPU (median). The wall delays of
 * a probe posted with invokeLater every 10 ms are printed beside them (they depend on the machine's load). The
 * figures go to docs/performance.md.
 */
@Isolated("it measures the event thread: nothing else of the suite runs meanwhile")
class DesktopLoadTest {

    private static final int DRONES = 100;
    private static final int PER_ROW = 10;
    private static final double SPACING_M = 40;
    private static final double LEG_M = 250;
    private static final Duration MEASURED = Duration.ofSeconds(10);

    @TempDir
    Path temp;

    @BeforeEach
    void display() {
        GuiHarness.assumeDisplay();
    }

    @Test
    void theEventThreadStaysResponsiveWithAHundredDronesOnTheMap() throws Exception {
        try (GuiHarness h = new GuiHarness(temp)) {
            h.robot();
            // 40 m apart, each drone hears its neighbours (60 m range): bands on the map, no risk between them
            SettingsCheck check = new SettingsCheck(Map.of());
            SettingsCheck.ProtocolChoice protocol = SettingsCheck.thesis(Map.of());
            SettingsCheck.Checked checked = new SettingsCheck.Checked(grid(), DRONES, "emulated", 1, 5, 1,
                    new FixedRange(60), null, VehicleOptions.defaults(), 100, 1, true,
                    protocol.with(check.protocol(protocol)), List.of(SettingsCheck.THESIS));
            DesktopSettings settings = DesktopSettings.defaults().withAutomatic(true);
            MainWindow window = GuiActionRunner.execute(() -> {
                MainWindow w = new MainWindow(h.context, settings.withScenarioFolder(""), checked, protocol);
                w.setVisible(true);
                w.start();
                return w;
            });
            try {
                GuiHarness.await("the test to start", Duration.ofMinutes(3), () -> GuiActionRunner.execute(
                        () -> window.lastSnapshot() != null && window.lastSnapshot().testTimeS() > 2));
            } catch (AssertionError e) {
                throw new AssertionError(e.getMessage() + "; log:\n" + GuiActionRunner.execute(window::logText), e);
            }

            List<Double> delaysMs = Collections.synchronizedList(new ArrayList<>());
            List<Double> paintsMs = Collections.synchronizedList(new ArrayList<>());
            List<Double> paintsCpuMs = Collections.synchronizedList(new ArrayList<>());
            long[] lastPaint = {GuiActionRunner.execute(() -> window.map().paintCount())};
            ThreadMXBean threads = ManagementFactory.getThreadMXBean();
            long edt = GuiActionRunner.execute(() -> Thread.currentThread().getId());
            long edtCpuStart = threads.getThreadCpuTime(edt);
            long start = System.nanoTime();
            long end = start + MEASURED.toNanos();
            while (System.nanoTime() < end) {
                long posted = System.nanoTime();
                SwingUtilities.invokeLater(() -> {
                    delaysMs.add((System.nanoTime() - posted) / 1e6);
                    long n = window.map().paintCount();
                    if (n != lastPaint[0]) {
                        lastPaint[0] = n;
                        paintsMs.add(window.map().lastPaintNanos() / 1e6);
                        paintsCpuMs.add(window.map().lastPaintCpuNanos() / 1e6);
                    }
                });
                Thread.sleep(10);
            }
            double edtBusy = (threads.getThreadCpuTime(edt) - edtCpuStart) / (double) (System.nanoTime() - start);
            int rows = GuiActionRunner.execute(() -> window.progress().isVisible() ? window.progress().rows() : 0);
            GuiActionRunner.execute(window::requestExit);
            // a hundred drones land and stop; the shutdown dialog may then wait for its Close (warnings)
            GuiHarness.await("every vehicle stopped", Duration.ofMinutes(3),
                    () -> !GuiActionRunner.execute(window::running));
            GuiActionRunner.execute(window::requestExit);
            assertThat(h.exited.await(30, TimeUnit.SECONDS)).isTrue();

            List<Double> paints = sorted(paintsMs);
            List<Double> cpu = sorted(paintsCpuMs);
            List<Double> delays = sorted(delaysMs);
            double worst = delays.get(delays.size() - 1);
            double median = paints.get(paints.size() / 2);
            System.out.printf(Locale.ROOT, "desktop, %d drones (load average %.1f): %d probes, invokeLater delay "
                            + "median %.1f ms, 99th percentile %.1f ms, worst %.1f ms; %d map paints, wall median "
                            + "%.2f ms (worst %.2f ms), CPU median %.2f ms (worst %.2f ms); event thread busy %.0f %%"
                            + "%n", DRONES,
                    ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage(), delays.size(),
                    delays.get(delays.size() / 2), delays.get(delays.size() * 99 / 100), worst, paints.size(),
                    median, paints.get(paints.size() - 1), cpu.get(cpu.size() / 2), cpu.get(cpu.size() - 1),
                    edtBusy * 100);
            assertThat(rows).as("the progress dialog's rows").isEqualTo(DRONES);
            assertThat(paints).hasSizeGreaterThan(20);
            // what the desktop costs the event thread, in CPU time: the probes' wall delays (printed above) measure
            // the machine's load as much as the desktop (beside two CPU hogs the 99th percentile went from under
            // 100 ms to 450 ms with the same code), and a result must not depend on how busy the machine is
            assertThat(edtBusy).as("the event thread's share of the wall time it ran").isLessThan(0.5);
            assertThat(cpu.get(cpu.size() / 2)).as("median map paint, CPU ms").isLessThan(20);
        }
    }

    private static List<Double> sorted(List<Double> values) {
        List<Double> s = new ArrayList<>(values);
        Collections.sort(s);
        return s;
    }

    /** 100 drones on a 10 × 10 grid, each flying north and back. */
    private static Scenario grid() {
        GeoPoint origin = new GeoPoint(39.48, -0.35, 0);
        Utm utm = Utm.containing(origin);
        UtmPoint o = utm.toUtm(origin);
        List<Mission> missions = new ArrayList<>();
        List<Double> speeds = new ArrayList<>();
        for (int i = 0; i < DRONES; i++) {
            double east = o.eastingM() + SPACING_M * (i % PER_ROW);
            double north = o.northingM() + SPACING_M * (i / PER_ROW);
            GeoPoint start = at(utm, o, east, north);
            GeoPoint far = at(utm, o, east, north + LEG_M);
            missions.add(new Mission("drone " + (i + 1), Path.of("generated"), List.of(MissionItem.waypoint(start),
                    MissionItem.waypoint(far), MissionItem.waypoint(start))));
            speeds.add(5.0);
        }
        return new Scenario("grid-100", Path.of("generated"), missions, speeds);
    }

    private static GeoPoint at(Utm utm, UtmPoint o, double east, double north) {
        GeoPoint p = utm.toGeo(new UtmPoint(east, north, 0, o.zone(), o.south()));
        return new GeoPoint(p.latDeg(), p.lonDeg(), 10);
    }
}
