package org.collisionsim.gui;

import java.awt.Component;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.BooleanSupplier;
import javax.imageio.ImageIO;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;
import org.collisionsim.experiment.DroneSnapshot;
import org.collisionsim.experiment.FleetSnapshot;
import org.collisionsim.api.InputException;
import org.collisionsim.api.Overlay;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.ProtocolStates;
import org.collisionsim.report.ResultsReader;
import org.collisionsim.report.RunResult;
import org.collisionsim.report.TrackSample;

/**
 * {@code collisionsim gui --screenshot DIR}: the pictures of docs/gui.md, taken from the real windows on a real
 * emulated run: the configuration and protocol dialogs, the main window in the middle of an avoidance (bands
 * showing) with the progress dialog, the results dialog with its summary and both plots, and the replay of the
 * run's results folder in the middle of the avoidance.
 */
public final class Screenshots {

    private static final Duration RUN_TIMEOUT = Duration.ofMinutes(5);
    private static final int MIN_BAND_POINTS = 10;

    private final DesktopContext context;

    public Screenshots(DesktopContext context) {
        this.context = context;
    }

    public void take(Path scenario, Path outDir) throws Exception {
        Files.createDirectories(outDir);
        DesktopSettings settings = DesktopSettings.defaults().withScenarioFolder(scenario.toString())
                .withAutomatic(true);
        SettingsCheck checker = new SettingsCheck(context.env(), context.plugins());

        ConfigDialog config = onEdt(() -> new ConfigDialog(null, settings, checker)
                .withReplay(new ReplayOpener(context)));
        await("the configuration to be checked", () -> onEdtQuiet(() -> config.checkedNow() != null));
        capture(config, outDir.resolve("config.png"));
        SettingsCheck.Checked checked = onEdt(config::checkedNow);
        onEdt(() -> {
            config.dispose();
            return null;
        });

        ProtocolDialog protocol = onEdt(() -> new ProtocolDialog(null, checked.protocol(), checker));
        await("the protocol values to be checked", () -> onEdtQuiet(() -> protocol.checkedNow() != null));
        capture(protocol, outDir.resolve("protocol.png"));
        onEdt(() -> {
            protocol.dispose();
            return null;
        });
        // another plug-in's own parameters (the one `collisionsim protocols` lists as dtn)
        ProtocolDialog dtn = onEdt(() -> new ProtocolDialog(null, SettingsCheck.choice(checker.catalog(), "dtn",
                Map.of()), checker));
        await("the dtn values to be checked", () -> onEdtQuiet(() -> dtn.checkedNow() != null));
        capture(dtn, outDir.resolve("protocol-dtn.png"));
        onEdt(() -> {
            dtn.dispose();
            return null;
        });

        AtomicReference<Boolean> finished = new AtomicReference<>(false);
        MainWindow main = onEdt(() -> {
            MainWindow w = new MainWindow(context, settings, checked, checked.protocol());
            w.setSize(1280, 860);
            w.whenFinished(r -> finished.set(true));
            w.setVisible(true);
            w.start();
            return w;
        });
        await("an avoidance with its bands on the map", () -> onEdtQuiet(() -> avoiding(main.lastSnapshot())));
        onEdt(() -> {
            main.map().focusOnDrones();
            return null;
        });
        Thread.sleep(300); // one more refresh with the new view
        capture(main, outDir.resolve("main-avoidance.png"));
        capture(main.progress(), outDir.resolve("progress.png"));
        await("the run to end and its results to show", () -> finished.get()
                && onEdtQuiet(() -> main.resultsDialog() != null));
        ResultsDialog results = onEdt(main::resultsDialog);
        String[] names = {"results-summary.png", "results-distance.png", "results-speed.png"};
        for (int i = 0; i < names.length; i++) {
            int tab = i;
            onEdt(() -> {
                results.showTab(tab);
                return null;
            });
            Thread.sleep(200);
            capture(results, outDir.resolve(names[i]));
        }
        capture(main, outDir.resolve("main-finished.png"));
        battery(scenario, outDir);

        Path runDir = onEdt(main::runDir);
        await("the protocol states beside the results", () -> Files.exists(runDir.resolve(ProtocolStates.FILE)));
        ResultsReader.Folder folder = new ResultsReader().read(runDir);
        ReplayWindow replay = onEdt(() -> {
            ReplayWindow w = new ReplayOpener(context).show(folder, () -> { });
            w.setSize(1100, 800);
            return w;
        });
        double acting = actingAt(folder.result());
        onEdt(() -> {
            replay.seek(acting);
            replay.map().focusOnDrones();
            return null;
        });
        Thread.sleep(300);
        capture(replay, outDir.resolve("replay.png"));
        onEdt(() -> {
            replay.dispose();
            return null;
        });
        onEdt(() -> {
            main.requestExit();
            return null;
        });
    }

    /**
     * The battery window: the scenario with and without avoidance for two seeds, two runs at once; mid-battery
     * once a run has finished (so the time left shows), and at the end with the tables.
     */
    private void battery(Path scenario, Path outDir) throws Exception {
        Path folder = Files.createTempDirectory("collisionsim-screenshot-battery-");
        try {
            Folders.copy(scenario, folder.resolve(scenario.getFileName().toString()));
            context.prefs().put("battery.runs", "2");
            context.prefs().put("battery.jobs", "2");
            context.prefs().put("battery.speedup", "15");
            BatteryWindow window = onEdt(() -> {
                BatteryWindow w = new BatteryWindow(context, DesktopSettings.load(context.prefs()), folder);
                w.setSize(1150, 720);
                w.setVisible(true);
                return w;
            });
            await("the battery's values to be checked", () -> onEdtQuiet(window::startEnabled));
            onEdt(() -> {
                window.startBattery();
                return null;
            });
            await("a run of the battery to finish", () -> onEdtQuiet(() -> window.finishedRuns() >= 1
                    && window.batteryRunning()));
            Thread.sleep(700); // one more refresh of the progress
            capture(window, outDir.resolve("battery-progress.png"));
            await("the battery to end", () -> onEdtQuiet(() -> window.batteryDir() != null));
            capture(window, outDir.resolve("battery-results.png"));
            onEdt(() -> {
                window.requestClose();
                return null;
            });
        } finally {
            Folders.deleteLater(context.io(), folder);
        }
    }

    /** The middle of the longest span a drone flew in a mode of the protocol's (moved aside, waiting). */
    private static double actingAt(RunResult r) {
        double bestS = -1;
        double at = 0;
        for (DroneResult d : r.drones()) {
            boolean afterAuto = false;
            double from = Double.NaN;
            for (TrackSample t : d.track()) {
                afterAuto |= "AUTO".equals(t.mode());
                boolean acting = ReplayWindow.ACTING.equals(ReplayWindow.state(t, afterAuto));
                if (acting && Double.isNaN(from)) {
                    from = t.timeS();
                } else if (!acting && !Double.isNaN(from)) {
                    if (t.timeS() - from > bestS) {
                        bestS = t.timeS() - from;
                        at = (from + t.timeS()) / 2;
                    }
                    from = Double.NaN;
                }
            }
        }
        return at;
    }

    /** Mid-avoidance: a drone passing by the one that let it, its predicted route received as a long band. */
    private static boolean avoiding(FleetSnapshot s) {
        if (s == null) {
            return false;
        }
        boolean passing = s.drones().stream().anyMatch(d -> "PASSING_BY".equals(d.protocol().state()));
        boolean bands = s.drones().stream().map(DroneSnapshot::protocol).flatMap(p -> p.overlays().stream())
                .anyMatch(o -> o.kind() == Overlay.Kind.BAND && o.label().contains("as received")
                        && o.points().size() >= MIN_BAND_POINTS);
        return passing && bands;
    }

    private static void capture(Component window, Path file) throws Exception {
        BufferedImage image = onEdt(() -> {
            JComponent root = (JComponent) SwingUtilities.getRootPane(window);
            BufferedImage img = new BufferedImage(root.getWidth(), root.getHeight(), BufferedImage.TYPE_INT_RGB);
            Graphics2D g = img.createGraphics();
            root.printAll(g);
            g.dispose();
            return img;
        });
        ImageIO.write(image, "png", file.toFile());
    }

    private static void await(String what, BooleanSupplier condition) throws InterruptedException, InputException {
        long deadline = System.nanoTime() + RUN_TIMEOUT.toNanos();
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new InputException("--screenshot: gave up waiting for " + what);
            }
            Thread.sleep(50);
        }
    }

    private static <T> T onEdt(Callable<T> work) throws Exception {
        AtomicReference<T> out = new AtomicReference<>();
        AtomicReference<Exception> failed = new AtomicReference<>();
        try {
            SwingUtilities.invokeAndWait(() -> {
                try {
                    out.set(work.call());
                } catch (Exception e) {
                    failed.set(e);
                }
            });
        } catch (InvocationTargetException e) {
            throw new IOException(e.getCause());
        }
        if (failed.get() != null) {
            throw failed.get();
        }
        return out.get();
    }

    private static boolean onEdtQuiet(Callable<Boolean> work) {
        try {
            return onEdt(work);
        } catch (Exception e) {
            return false;
        }
    }
}
