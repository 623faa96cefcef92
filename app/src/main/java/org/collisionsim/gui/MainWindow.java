package org.collisionsim.gui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.Font;
import java.awt.GridLayout;
import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JDialog;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTextArea;
import javax.swing.SwingUtilities;
import org.collisionsim.experiment.FleetSnapshot;
import org.collisionsim.experiment.Phase;
import org.collisionsim.experiment.RunControl;
import org.collisionsim.experiment.RunInfo;
import org.collisionsim.experiment.RunSpec;
import org.collisionsim.experiment.Runner;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.InputException;
import org.collisionsim.report.CollisionRecord;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.ProtocolStates;
import org.collisionsim.report.RunResult;

/**
 * The main window (figs. 4–6, 9): the log top left, the buttons to its right with the lifecycle rules of SPEC §3
 * (Take off at ready to fly, Start test at ready to begin test, Exit except while the vehicles boot) and an
 * "automatic" tick that presses them itself, and the map below. One run per window. The run goes on its own
 * thread; what it reports arrives through a {@link SwingRelay}. Closing the window stops the run at any phase
 * ({@link RunControl#stop}) and shows the shutdown progress.
 */
final class MainWindow extends JFrame implements SwingRelay.Sink {

    private static final int MAX_LOG_CHARS = 400_000;

    private final DesktopContext context;
    private final DesktopSettings settings;
    private final SettingsCheck.Checked checked;
    private final SettingsCheck.ProtocolChoice protocol;
    private final RunControl control = RunControl.manual();
    private final JTextArea log = new JTextArea(8, 60);
    private final JButton takeOff = button("takeOff", "Take off");
    private final JButton startTest = button("startTest", "Start test");
    private final JButton exit = button("exit", "Exit");
    private final JCheckBox automatic = new JCheckBox("automatic");
    private final JButton progressButton = button("showProgress", "Progress");
    private final JButton fit = button("fitAll", "Fit all");
    private final JButton replay = button("replay", "Replay…");
    private final JLabel status = new JLabel(" ");
    private final MapView map;
    private final ProgressDialog progress;
    private final List<Consumer<RunResult>> resultWatchers = new ArrayList<>();
    /** Every drone's protocol state as the map showed it, for the results folder (the replay's colours). */
    private final ProtocolStates states = new ProtocolStates();

    private Thread runThread;
    private Path runDir;
    private RunInfo info;
    private Phase phase = Phase.CONFIGURING;
    private RunResult result;
    private FleetSnapshot lastSnapshot;
    private ShutdownDialog shutdown;
    private ResultsDialog results;
    /** The collision message while it is shown: the results wait for it, rather than cover it. */
    private JDialog collisionDialog;
    private boolean collisionShown;
    private final List<String> shutdownWarnings = new ArrayList<>();

    MainWindow(DesktopContext context, DesktopSettings settings, SettingsCheck.Checked checked,
               SettingsCheck.ProtocolChoice protocol) {
        super("CollisionSimulator — " + checked.scenario().name());
        setName("main");
        this.context = context;
        this.settings = settings;
        this.checked = checked;
        this.protocol = protocol;
        map = new MapView(XyzTiles.create(settings.tileUrl(), context.tileCacheDir()), checked.minRedrawPx());
        progress = new ProgressDialog(this);

        log.setName("log");
        log.setEditable(false);
        log.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 12));
        automatic.setName("automatic");
        automatic.setSelected(settings.automatic());
        // decided by the engine at the instant the drones are ready, as on the command line, not by a click the
        // event thread makes later in wall time: a watched automatic run is the battery's run
        control.automatic(settings.automatic());
        automatic.addActionListener(e -> {
            context.prefs().putBoolean("automatic", automatic.isSelected());
            control.automatic(automatic.isSelected());
        });
        takeOff.addActionListener(e -> {
            takeOff.setEnabled(false);
            control.takeOff();
        });
        startTest.addActionListener(e -> {
            startTest.setEnabled(false);
            control.startTest();
        });
        exit.addActionListener(e -> requestExit());
        progressButton.addActionListener(e -> progress.setVisible(true));
        fit.addActionListener(e -> map.fitAll());
        replay.addActionListener(e -> new ReplayOpener(context).choose(this, m -> JOptionPane.showMessageDialog(
                this, m, "Replay", JOptionPane.ERROR_MESSAGE)));
        status.setName("status");

        JPanel controls = new JPanel(new GridLayout(0, 1, 4, 4));
        controls.setBorder(BorderFactory.createEmptyBorder(4, 4, 4, 4));
        for (JButton b : List.of(takeOff, startTest, exit)) {
            controls.add(b);
        }
        controls.add(automatic);
        JPanel view = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        view.add(progressButton);
        view.add(fit);
        view.add(replay);
        controls.add(view);
        JPanel top = new JPanel(new BorderLayout());
        top.add(new JScrollPane(log), BorderLayout.CENTER);
        top.add(controls, BorderLayout.EAST);
        status.setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));

        add(top, BorderLayout.NORTH);
        add(map, BorderLayout.CENTER);
        add(status, BorderLayout.SOUTH);
        enableFor(Phase.CONFIGURING);

        setDefaultCloseOperation(DO_NOTHING_ON_CLOSE);
        addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                requestExit();
            }
        });
        setSize(new Dimension(context.prefs().getInt("window.width", 1200),
                context.prefs().getInt("window.height", 850)));
        setLocationByPlatform(true);
    }

    /** Starts the vehicles and the run on its own thread. */
    void start() throws IOException, InputException {
        runDir = Files.createTempDirectory("collisionsim-run-");
        RunSpec spec = checked.spec(protocol, context.configDir(), runDir);
        SwingRelay relay = new SwingRelay(this, checked.refreshMs(), checked.speedup());
        line("collisionsim: " + spec.scenario().name() + " with " + spec.experiment().drones() + " drones on "
                + spec.backend() + ", protocol " + spec.protocol().name() + ", speed-up "
                + spec.experiment().speedup());
        enableFor(Phase.STARTING);
        runThread = new Thread(() -> {
            String failure = null;
            try {
                new Runner().run(spec, relay, control);
            } catch (InputException | IOException e) {
                failure = e.getMessage();
            } catch (RuntimeException e) {
                failure = "internal error: " + e;
            }
            String f = failure;
            SwingUtilities.invokeLater(() -> runEnded(f));
        }, "experiment");
        runThread.start();
    }

    /** Called with the run's result once it is built (tests, the screenshot command). */
    void whenFinished(Consumer<RunResult> watcher) {
        resultWatchers.add(watcher);
    }

    MapView map() {
        return map;
    }

    /** The engine's results folder of this run (until the window closes). */
    Path runDir() {
        return runDir;
    }

    ProgressDialog progress() {
        return progress;
    }

    ResultsDialog resultsDialog() {
        return results;
    }

    /** Whether the run (vehicles included) is still going. */
    boolean running() {
        return runThread != null && runThread.isAlive();
    }

    String logText() {
        return log.getText();
    }

    FleetSnapshot lastSnapshot() {
        return lastSnapshot;
    }

    @Override
    public void runStarted(RunInfo i) {
        info = i;
        map.show(i);
    }

    @Override
    public void phase(Phase p, double simS) {
        phase = p;
        enableFor(p);
        map.caption(p.label());
        if (p == Phase.TEST_IN_PROGRESS && !progress.isVisible()) {
            progress.setLocation(getX() + getWidth() - progress.getWidth() - 20, getY() + getHeight()
                    - progress.getHeight() - 40);
            progress.setVisible(true);
        }
    }

    @Override
    public void line(String text) {
        log.append(text + "\n");
        if (log.getDocument().getLength() > MAX_LOG_CHARS) {
            log.replaceRange("", 0, log.getDocument().getLength() - MAX_LOG_CHARS / 2);
        }
        log.setCaretPosition(log.getDocument().getLength());
        if (shutdown != null) {
            shutdown.line(text);
            if (text.contains("warning")) {
                shutdownWarnings.add(text);
            }
        }
    }

    @Override
    public void snapshot(FleetSnapshot s) {
        lastSnapshot = s;
        s.drones().forEach(d -> states.observe(d.id(), s.simS(), d.protocol().state()));
        map.show(s);
        progress.show(s);
        status.setText(String.format(Locale.ROOT, "%s · simulated %.1f s · test %s · min separation %s%s",
                s.phase().label(), s.simS(), Double.isNaN(s.testTimeS()) ? "—"
                        : String.format(Locale.ROOT, "%.1f s", s.testTimeS()),
                Double.isNaN(s.separations().minM()) ? "—" : s.separations().brief(),
                s.pacing() == null ? "" : String.format(Locale.ROOT, " · speed-up %.0f× asked, %.1f× achieved",
                        s.pacing().requestedSpeedup(), s.pacing().achievedSpeedup())));
        if (!collisionShown && !s.collisions().isEmpty()) {
            collisionShown = true;
            collision(s.collisions().get(0));
        }
    }

    @Override
    public void finished(RunResult r) {
        result = r;
        resultWatchers.forEach(w -> w.accept(r));
    }

    /** The collision dialog (fig. 20): which drones collided; every drone lands. */
    private void collision(CollisionRecord c) {
        String text = String.format(Locale.ROOT, "Drones %d and %d collided at %.1f s (%s): %s "
                        + "Every drone lands.", c.droneA(), c.droneB(), c.timeS(), c.separation(),
                checked.protocolOn() ? "the collision avoidance protocol failed." : "the protocol was off.");
        line("collision: " + text);
        JOptionPane pane = new JOptionPane(text, JOptionPane.ERROR_MESSAGE);
        JDialog dialog = pane.createDialog(this, "Collision");
        dialog.setName("collision");
        dialog.setModal(false);
        collisionDialog = dialog;
        dialog.setVisible(true);
    }

    /** SPEC §3: Take off at ready to fly, Start test at ready to begin test, Exit except while booting. */
    private void enableFor(Phase p) {
        takeOff.setEnabled(p == Phase.READY_TO_FLY);
        startTest.setEnabled(p == Phase.READY_TO_BEGIN);
        exit.setEnabled(p != Phase.STARTING);
    }

    /** Exit or the window's close box: stops a run still going (any phase), else closes. */
    void requestExit() {
        context.prefs().putInt("window.width", getWidth());
        context.prefs().putInt("window.height", getHeight());
        if (running()) {
            if (shutdown == null) {
                control.stop("window closed");
                shutdown = new ShutdownDialog(this, this::close);
                if (lastSnapshot != null) {
                    lastSnapshot.drones().forEach(d -> shutdown.line("drone " + d.id() + ": landing and stopping"));
                }
                shutdown.setVisible(true);
            }
            return;
        }
        close();
    }

    private void runEnded(String failure) {
        enableFor(Phase.SHUTTING_DOWN);
        if (failure != null) {
            line("collisionsim: " + failure);
            shutdownWarnings.add(failure);
        }
        if (shutdown != null) {
            if (result != null) {
                for (DroneResult d : result.drones()) {
                    if (!d.landed()) {
                        shutdownWarnings.add("drone " + d.id() + " had not landed when its vehicle was stopped");
                    } else {
                        shutdown.line("drone " + d.id() + ": landed, vehicle stopped");
                    }
                }
            }
            shutdown.done(List.copyOf(shutdownWarnings), this::close);
            return;
        }
        if (failure != null && result == null) {
            JOptionPane.showMessageDialog(this, failure, "The run could not start", JOptionPane.ERROR_MESSAGE);
            return;
        }
        if (result != null) {
            progress.setVisible(false);
            results = new ResultsDialog(this, result, missions(), suggestedResults(), context.io());
            Map<Integer, List<ProtocolStates.Change>> changes = states.changes();
            results.alsoSave(changes);
            Path dir = runDir;
            context.io().execute(() -> {
                try {
                    ProtocolStates.write(changes, dir);
                } catch (IOException e) {
                    // the engine's copy only loses the states; Save writes them where the user wants them
                }
            });
            ResultsDialog shown = results;
            if (collisionDialog != null && collisionDialog.isShowing()) {
                // OK hides the option pane's dialog (it is not disposed)
                collisionDialog.addComponentListener(new ComponentAdapter() {
                    @Override
                    public void componentHidden(ComponentEvent e) {
                        shown.setVisible(true);
                    }
                });
            } else {
                shown.setVisible(true);
            }
        }
    }

    private Map<Integer, List<GeoPoint>> missions() {
        return info == null ? Map.of() : info.missions();
    }

    private Path suggestedResults() {
        String stamp = LocalDateTime.now().format(DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss"));
        return context.resultsDir().resolve(checked.scenario().name() + "-" + stamp);
    }

    private void close() {
        progress.dispose();
        if (results != null) {
            results.dispose();
        }
        dispose();
        map.tiles().dispose();
        deleteRunDir();
        context.onExit().run();
    }

    /** The engine's own copy of the results: the user saves them where they like, or discards them. */
    private void deleteRunDir() {
        if (runDir == null) {
            return;
        }
        Folders.deleteLater(context.io(), runDir);
    }

    private static JButton button(String name, String text) {
        JButton b = new JButton(text);
        b.setName(name);
        return b;
    }
}
