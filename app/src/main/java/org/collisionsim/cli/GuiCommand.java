package org.collisionsim.cli;

import java.awt.GraphicsEnvironment;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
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
import org.collisionsim.experiment.ProtocolCatalog;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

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

    @Option(names = "--protocol-jar", paramLabel = "FILE", description = "A jar of protocol plug-ins for the "
            + "configuration's choice (repeatable); the jars of protocols/ are always loaded (a broken one there is "
            + "skipped with a warning).")
    List<Path> protocolJars = new ArrayList<>();

    @Spec
    CommandSpec command;

    @Override
    public Integer call() throws Exception {
        ProtocolCatalog plugins = plugins(); // before the display: a broken jar named here is bad input, as for run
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
                    new Screenshots(context(scratch, plugins, io, closed::countDown)).take(
                            scenario != null ? scenario : home.resolve("missions/thesis/2-head-on"), screenshotDir);
                    closed.await();
                } finally {
                    scratch.removeNode();
                }
                System.out.println("collisionsim: screenshots written to " + screenshotDir);
                return 0;
            }
            DesktopContext context = context(Preferences.userRoot().node(PREFS_NODE), plugins, io, closed::countDown);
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

    /** The desktop's plug-ins: the program's, --protocol-jar's and protocols/'s (a skipped jar said on stderr). */
    ProtocolCatalog plugins() throws InputException {
        ProtocolCatalog plugins = ProtocolCatalog.load(FlightOptions.plugins(protocolJars));
        FlightOptions.warn(plugins.warnings(), command.commandLine().getErr());
        return plugins;
    }

    private static DesktopContext context(Preferences prefs, ProtocolCatalog plugins, ExecutorService io,
                                          Runnable onExit) {
        String xdg = System.getenv("XDG_CACHE_HOME");
        Path cache = (xdg != null && !xdg.isBlank() ? Path.of(xdg) : Path.of(System.getProperty("user.home"),
                ".cache")).resolve("collisionsim").resolve("tiles");
        return new DesktopContext(prefs, FlightOptions.configDir(), cache, Path.of("results"), System.getenv(), plugins,
                io, onExit);
    }
}
