package org.collisionsim.cli;

import java.awt.GraphicsEnvironment;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.prefs.Preferences;
import org.collisionsim.gui.BatteryWindow;
import org.collisionsim.gui.Desktop;
import org.collisionsim.gui.DesktopContext;
import org.collisionsim.gui.Screenshots;
import org.collisionsim.api.InputException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code collisionsim gui [SCENARIO]}: the researcher's desktop (docs/gui.md). */
@Command(name = "gui", mixinStandardHelpOptions = true,
        description = "Open the desktop: configure, watch and analyse a run on a map (needs a display).")
final class GuiCommand implements Callable<Integer> {

    /** Where the desktop remembers its last values and window size. */
    static final String PREFS_NODE = "/org/collisionsim/desktop";

    @Parameters(paramLabel = "SCENARIO", arity = "0..1", description = "A scenario folder to pre-fill.")
    Path scenario;

    @Option(names = "--screenshot", paramLabel = "DIR", description = "Fly SCENARIO (default "
            + "missions/thesis/2-head-on) through the desktop and write its windows as PNGs into DIR, then exit.")
    Path screenshotDir;

    @Option(names = "--battery", paramLabel = "DIR", description = "Open the battery window with this folder of "
            + "scenarios (e.g. missions/thesis) instead of the configuration.")
    Path batteryDir;
    @Option(names = "--replay", paramLabel = "DIR", description = "Replay a results folder (written by `run` or "
            + "the desktop's Save) on the map.")
    Path replayDir;

    @Override
    public Integer call() throws Exception {
        if (GraphicsEnvironment.isHeadless()) {
            throw new InputException("gui: no display (set DISPLAY, or run under Xvfb); `run` and `battery` "
                    + "work without one");
        }
        if (batteryDir != null && !Files.isDirectory(batteryDir)) {
            throw new InputException(batteryDir, "not a folder of scenarios");
        }
        Desktop.installLook();
        CountDownLatch closed = new CountDownLatch(1);
        ExecutorService io = Executors.newSingleThreadExecutor(r -> {
            Thread t = new Thread(r, "desktop-io");
            t.setDaemon(true);
            return t;
        });
        try {
            Path home = Path.of(System.getProperty("collisionsim.home", "."));
            if (screenshotDir != null) {
                Preferences scratch = Preferences.userRoot().node(PREFS_NODE + "-screenshot");
                try {
                    new Screenshots(context(scratch, home, io, closed::countDown)).take(
                            scenario != null ? scenario : home.resolve("missions/thesis/2-head-on"), screenshotDir);
                    closed.await();
                } finally {
                    scratch.removeNode();
                }
                System.out.println("collisionsim: screenshots written to " + screenshotDir);
                return 0;
            }
            DesktopContext context = context(Preferences.userRoot().node(PREFS_NODE), home, io, closed::countDown);
            if (replayDir != null) {
                new Desktop(context).replay(replayDir);
            } else if (batteryDir != null) {
                BatteryWindow.launch(context, batteryDir);
            } else {
                new Desktop(context).launch(scenario);
            }
            closed.await();
            return 0;
        } finally {
            io.shutdown();
        }
    }

    private static DesktopContext context(Preferences prefs, Path home, ExecutorService io, Runnable onExit) {
        String xdg = System.getenv("XDG_CACHE_HOME");
        Path cache = (xdg != null && !xdg.isBlank() ? Path.of(xdg) : Path.of(System.getProperty("user.home"),
                ".cache")).resolve("collisionsim").resolve("tiles");
        return new DesktopContext(prefs, FlightOptions.configDir(), cache, Path.of("results"), System.getenv(), io,
                onExit);
    }
}
