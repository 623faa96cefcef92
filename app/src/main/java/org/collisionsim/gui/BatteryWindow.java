package org.collisionsim.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.List;
import java.util.Map;
import javax.swing.BorderFactory;
import javax.swing.Box;
import javax.swing.BoxLayout;
import javax.swing.JButton;
import javax.swing.JFileChooser;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JScrollPane;
import javax.swing.JTable;
import javax.swing.JTextField;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import javax.swing.table.DefaultTableModel;
import javax.swing.table.TableColumn;
import org.collisionsim.battery.BatteryPlan;
import org.collisionsim.battery.BatteryResults;
import org.collisionsim.battery.BatteryStop;
import org.collisionsim.battery.LocalExecutor;
import org.collisionsim.battery.PlannedRun;
import org.collisionsim.battery.RunLogs;
import org.collisionsim.battery.RunTask;
import org.collisionsim.clock.ClockMode;
import org.collisionsim.experiment.ExperimentListener;
import org.collisionsim.experiment.ForwardingListener;
import org.collisionsim.experiment.Phase;
import org.collisionsim.api.InputException;
import org.collisionsim.report.BatteryReport;
import org.collisionsim.vehicle.sitl.SitlBackend;

/**
 * A battery from the desktop: a folder of scenarios, flown with and without avoidance for some seeds by the
 * engine of {@code battery} ({@link BatteryPlan}, {@link LocalExecutor}, {@link BatteryResults}); a progress bar
 * with the runs under way and the time left; at the end the tables of battery.txt, and Save, which writes the
 * battery folder {@code battery} writes. Cancel stops it: the runs under way land and stop, the rest do not
 * start, and what finished is shown. One battery per window; it flies into a temporary folder on its own thread.
 */
public final class BatteryWindow extends JFrame {

    private static final int REFRESH_MS = 500;

    /** What the battery's thread hands back: its folder and plan (null if it could not start) and its report. */
    private record Finished(Path dir, BatteryPlan plan, List<BatteryReport.Table> tables, List<String> missing,
                            String failure) {
    }

    private final DesktopContext context;
    private final SettingsCheck settingsCheck;
    private final BatteryCheck checker;
    private final BackgroundCheck<BatteryCheck.Checked> background = new BackgroundCheck<>("battery-check");
    private final BatteryStop stop = new BatteryStop();
    private final BatteryCheck.Form initial;
    private Map<String, String> protocolValues;

    private final JTextField folder;
    private final JTextField runs;
    private final JTextField seed;
    private final JTextField jobs;
    private final JTextField speedup;
    private final JTextField link;
    private final JTextField minAltitudeM;
    private final List<JTextField> fields;
    private final JButton browse = button("battery.browse", "…");
    private final JButton protocol = button("battery.protocol", "Protocol…");
    private final JButton start = button("battery.start", "Start");
    private final JButton cancel = button("battery.cancel", "Cancel");
    private final JButton save = button("battery.save", "Save…");
    private final JButton close = button("battery.close", "Close");
    private final JLabel message = label("battery.message");
    private final JLabel status = label("battery.status");
    private final JProgressBar bar = new JProgressBar();
    private final JLabel timeLeft = label("battery.timeLeft");
    private final JLabel running = label("battery.running");
    private final JLabel summary = label("battery.summary");
    private final JPanel tables = new JPanel();
    private final Timer timer = new Timer(REFRESH_MS, e -> showProgress());

    private BatteryCheck.Checked checked;
    private BatteryProgress progress;
    private Thread worker;
    private Finished finished;
    private boolean closeWhenDone;

    BatteryWindow(DesktopContext context, DesktopSettings settings, Path scenarios) {
        super("CollisionSimulator — battery");
        setName("battery");
        this.context = context;
        this.settingsCheck = new SettingsCheck(context.env());
        this.checker = new BatteryCheck(settingsCheck, context.env(), context.configDir());
        BatteryCheck.Form remembered = BatteryCheck.Form.load(context.prefs(), settings);
        initial = scenarios == null ? remembered : remembered.withFolder(scenarios.toString());
        protocolValues = initial.protocol();
        folder = Form.field("battery.folder", initial.folder(), 30);
        runs = Form.field("battery.runs", initial.runs(), 6);
        seed = Form.field("battery.seed", initial.seed(), 10);
        jobs = Form.field("battery.jobs", initial.jobs(), 6);
        speedup = Form.field("battery.speedup", initial.speedup(), 6);
        link = Form.field("battery.link", initial.link(), 12);
        minAltitudeM = Form.field("battery.minAltitude", initial.minAltitudeM(), 6);
        fields = List.of(folder, runs, seed, jobs, speedup, link, minAltitudeM);

        JLabel vehicles = label("battery.vehicles");
        vehicles.setText(switch (initial.desktop().backend()) {
            case SitlBackend.NAME -> "ArduCopter SITL " + initial.desktop().sitlBinary();
            case SettingsCheck.VAGRANT -> "drone VMs of " + initial.desktop().vmFolder() + ", one run at a time";
            default -> "built-in emulator";
        });
        JPanel form = new JPanel();
        form.setLayout(new BoxLayout(form, BoxLayout.X_AXIS));
        form.add(new Form("Scenarios and seeds")
                .row("Folder of scenarios", folder, browse)
                .row("Runs per scenario", runs, new JLabel("seeds"))
                .row("First seed", seed, null)
                .row("Runs at once", jobs, null));
        form.add(new Form("Flight")
                .row("Speed-up", speedup, new JLabel("× (SITL; the emulator flies on virtual time)"))
                .row("Link model", link, new JLabel("unrestricted, fixed:R, 80211a, csma, ns3[:FILE]"))
                .row("Minimum altitude", minAltitudeM, new JLabel("m"))
                .row("Vehicles", vehicles, protocol));

        bar.setName("battery.progress");
        bar.setStringPainted(true);
        bar.setString("not started");
        JPanel progressPanel = new JPanel();
        progressPanel.setLayout(new BoxLayout(progressPanel, BoxLayout.Y_AXIS));
        progressPanel.setBorder(BorderFactory.createTitledBorder("Progress"));
        for (JLabel l : List.of(timeLeft, running)) {
            l.setAlignmentX(LEFT_ALIGNMENT);
        }
        bar.setAlignmentX(LEFT_ALIGNMENT);
        progressPanel.add(bar);
        progressPanel.add(timeLeft);
        progressPanel.add(running);
        tables.setLayout(new BoxLayout(tables, BoxLayout.Y_AXIS));
        JPanel results = new JPanel(new BorderLayout());
        results.setBorder(BorderFactory.createTitledBorder("Results (battery.txt)"));
        summary.setBorder(BorderFactory.createEmptyBorder(2, 4, 4, 4));
        results.add(summary, BorderLayout.NORTH);
        results.add(new JScrollPane(tables), BorderLayout.CENTER);
        JPanel middle = new JPanel(new BorderLayout());
        middle.add(progressPanel, BorderLayout.NORTH);
        middle.add(results, BorderLayout.CENTER);

        message.setForeground(new Color(0xB00020));
        JPanel messages = new JPanel();
        messages.setLayout(new BoxLayout(messages, BoxLayout.Y_AXIS));
        messages.add(message);
        messages.add(status);
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        for (JButton b : List.of(start, cancel, save, close)) {
            buttons.add(b);
        }
        JPanel south = new JPanel(new BorderLayout());
        south.setBorder(BorderFactory.createEmptyBorder(2, 8, 2, 4));
        south.add(messages, BorderLayout.CENTER);
        south.add(buttons, BorderLayout.EAST);

        JPanel content = new JPanel(new BorderLayout(4, 4));
        content.setBorder(BorderFactory.createEmptyBorder(6, 6, 6, 6));
        content.add(form, BorderLayout.NORTH);
        content.add(middle, BorderLayout.CENTER);
        content.add(south, BorderLayout.SOUTH);
        setContentPane(content);

        browse.addActionListener(e -> pickFolder());
        protocol.addActionListener(e -> editProtocol());
        start.addActionListener(e -> startBattery());
        cancel.addActionListener(e -> cancel("cancelled"));
        save.addActionListener(e -> pickSaveFolder());
        close.addActionListener(e -> requestClose());
        cancel.setEnabled(false);
        save.setEnabled(false);
        fields.forEach(f -> Form.onEdit(f, this::recheck));
        setDefaultCloseOperation(DO_NOTHING_ON_CLOSE);
        addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                requestClose();
            }
        });
        setSize(new Dimension(1150, 720));
        setLocationByPlatform(true);
        recheck();
    }

    /**
     * Opens a battery window from any thread ({@code gui --battery DIR}); the remembered configuration says how
     * the vehicles fly. Closing it ends the desktop ({@link DesktopContext#onExit}).
     */
    public static void launch(DesktopContext context, Path scenarios) {
        SwingUtilities.invokeLater(() -> new BatteryWindow(context, DesktopSettings.load(context.prefs()), scenarios)
                .setVisible(true));
    }

    /** Whether the battery (its runs and vehicles included) is still going. */
    boolean batteryRunning() {
        return worker != null && worker.isAlive();
    }

    /** The battery's folder once it has ended (null before, or if it could not start). */
    Path batteryDir() {
        return finished == null ? null : finished.dir();
    }

    BatteryCheck.Form form() {
        return new BatteryCheck.Form(folder.getText(), runs.getText(), seed.getText(), jobs.getText(),
                speedup.getText(), link.getText(), minAltitudeM.getText(), initial.desktop(),
                protocolValues);
    }

    private void recheck() {
        checked = null;
        start.setEnabled(false);
        message.setText("checking…");
        BatteryCheck.Form f = form();
        background.submit(() -> checker.check(f), ok -> {
            checked = ok;
            message.setText(" ");
            start.setEnabled(worker == null);
        }, failure -> {
            checked = null;
            message.setText(failure);
            start.setEnabled(false);
        });
    }

    boolean startEnabled() {
        return start.isEnabled();
    }

    /** Runs finished so far (the screenshot command). */
    int finishedRuns() {
        return progress == null ? 0 : progress.view().finished();
    }

    /** Start: the checked form's battery, on its own thread. */
    void startBattery() {
        BatteryCheck.Checked c = checked;
        if (c == null || worker != null) {
            return;
        }
        form().save(context.prefs());
        fields.forEach(f -> f.setEnabled(false));
        browse.setEnabled(false);
        protocol.setEnabled(false);
        start.setEnabled(false);
        cancel.setEnabled(true);
        int total = c.scenarios().size() * 2 * c.runs();
        progress = new BatteryProgress(total, System::nanoTime);
        bar.setMaximum(total);
        status.setText("battery of " + c.scenarios().size() + " scenarios × 2 × " + c.runs() + " seeds (" + total
                + " runs) on " + c.options().backend() + ", " + (c.options().clock() == ClockMode.VIRTUAL ? "virtual time"
                : "speed-up " + c.options().speedup()) + ", link "
                + c.options().link() + ", " + Math.min(c.jobs(), total) + " at once");
        worker = new Thread(() -> {
            Finished f = fly(c);
            SwingUtilities.invokeLater(() -> ended(f));
        }, "battery");
        worker.start();
        timer.start();
        showProgress();
    }

    /** On the battery's thread: the plan into a temporary folder, the runs, the report. */
    private Finished fly(BatteryCheck.Checked c) {
        Path dir = null;
        BatteryPlan plan = null;
        try {
            dir = Files.createTempDirectory("collisionsim-battery-");
            plan = c.writePlan(dir);
            RunTask task = new RunTask(plan, dir);
            try (RunLogs logs = new RunLogs(task)) {
                new LocalExecutor(c.jobs()).run(task, plan.runs(), r -> watched(r, logs.open(r)), done -> {
                    logs.close(done.run());
                    progress.finished(done);
                }, stop);
            }
            BatteryResults results = BatteryResults.collect(plan, dir);
            results.write(dir);
            return new Finished(dir, plan, BatteryReport.tables(results.scenarios(), plan.runsPerScenario()),
                    results.missing(), null);
        } catch (InputException | IOException e) {
            return new Finished(dir, plan, List.of(), List.of(), e.getMessage());
        } catch (InterruptedException e) {
            return new Finished(dir, plan, List.of(), List.of(), "interrupted");
        } catch (RuntimeException e) {
            return new Finished(dir, plan, List.of(), List.of(), "internal error: " + e);
        }
    }

    /** The run's run.log, and its phases to the progress. */
    private ExperimentListener watched(PlannedRun r, ExperimentListener log) {
        progress.phase(r, Phase.STARTING);
        return new ForwardingListener(log) {
            @Override
            public void phase(Phase phase, double simS) {
                progress.phase(r, phase);
                super.phase(phase, simS);
            }
        };
    }

    private void showProgress() {
        if (progress == null) {
            return;
        }
        BatteryProgress.View v = progress.view();
        bar.setValue(v.finished());
        bar.setString(v.finished() + " / " + v.total() + " runs"
                + (v.notCompleted() > 0 ? ", " + v.notCompleted() + " not completed" : ""));
        timeLeft.setText("elapsed " + BatteryProgress.format(v.elapsed()) + " · time left: "
                + (v.timeLeft() == null ? "estimated when the first run has finished"
                : "about " + BatteryProgress.format(v.timeLeft())));
        running.setText(v.running().isEmpty() ? " "
                : "<html>under way: " + String.join("<br>under way: ", v.running()) + "</html>");
    }

    private void ended(Finished f) {
        finished = f;
        timer.stop();
        showProgress();
        running.setText(" ");
        cancel.setEnabled(false);
        timeLeft.setText(stop.stopped() ? "stopped (" + stop.reason() + ")"
                : "done in " + BatteryProgress.format(progress.view().elapsed()));
        if (f.failure() != null) {
            message.setText(f.failure());
        } else {
            showTables(f);
            save.setEnabled(true);
        }
        if (closeWhenDone) {
            requestClose();
        }
    }

    private void showTables(Finished f) {
        int total = f.plan().runs().size();
        int withResults = total - f.missing().size();
        summary.setText(withResults + " of " + total + " runs have results"
                + (stop.stopped() ? " (the battery was " + stop.reason() + ")" : "")
                + (f.missing().isEmpty() ? "" : "; the others are listed in battery.txt and can be flown later "
                + "with battery-resume on the saved folder"));
        tables.removeAll();
        for (int i = 0; i < f.tables().size(); i++) {
            BatteryReport.Table t = f.tables().get(i);
            DefaultTableModel model = new DefaultTableModel(t.header().toArray(), 0);
            t.rows().forEach(r -> model.addRow(r.toArray()));
            JTable table = new JTable(model);
            table.setName("battery.table." + i);
            table.setEnabled(false);
            fitColumns(table);
            JScrollPane scroll = new JScrollPane(table);
            scroll.setBorder(BorderFactory.createTitledBorder(t.title()));
            int height = 60 + table.getRowHeight() * Math.max(1, t.rows().size());
            scroll.setPreferredSize(new Dimension(1000, height));
            scroll.setMaximumSize(new Dimension(Integer.MAX_VALUE, height));
            scroll.setAlignmentX(LEFT_ALIGNMENT);
            tables.add(scroll);
        }
        tables.add(Box.createVerticalGlue());
        tables.revalidate();
        tables.repaint();
    }

    /** Each column as wide as its widest cell, so that every figure reads whole (the window scrolls). */
    private static void fitColumns(JTable table) {
        table.setAutoResizeMode(JTable.AUTO_RESIZE_OFF);
        for (int c = 0; c < table.getColumnCount(); c++) {
            TableColumn column = table.getColumnModel().getColumn(c);
            int width = table.getTableHeader().getDefaultRenderer().getTableCellRendererComponent(table,
                    column.getHeaderValue(), false, false, -1, c).getPreferredSize().width;
            for (int r = 0; r < table.getRowCount(); r++) {
                width = Math.max(width, table.prepareRenderer(table.getCellRenderer(r, c), r, c)
                        .getPreferredSize().width);
            }
            column.setPreferredWidth(width + 16);
        }
    }

    private void cancel(String reason) {
        stop.stop(reason);
        cancel.setEnabled(false);
        status.setText("stopping: the runs under way land and their vehicles stop…");
    }

    private void pickFolder() {
        JFileChooser chooser = new JFileChooser(folder.getText().isBlank() ? "." : folder.getText());
        chooser.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        if (chooser.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
            folder.setText(chooser.getSelectedFile().getPath());
        }
    }

    private void editProtocol() {
        new ProtocolDialog(this, SettingsCheck.thesis(protocolValues), settingsCheck).ask().ifPresent(p -> {
            protocolValues = p.values();
            DesktopSettings.load(context.prefs()).withProtocol(p.values()).save(context.prefs());
            recheck();
        });
    }

    private void pickSaveFolder() {
        String stamp = LocalDateTime.now().format(DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss"));
        Path suggested = context.resultsDir().resolve("battery-" + stamp).toAbsolutePath();
        JFileChooser chooser = new JFileChooser(suggested.getParent().toFile());
        chooser.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        chooser.setSelectedFile(suggested.toFile());
        if (chooser.showSaveDialog(this) == JFileChooser.APPROVE_OPTION) {
            save(chooser.getSelectedFile().toPath());
        }
    }

    /**
     * Copies the battery folder there off the event thread, then reports it there again (as
     * {@code battery-report} would), so battery.txt names the saved folder; the status line says when it is done.
     */
    void save(Path target) {
        Finished f = finished;
        status.setText("saving to " + target + " …");
        context.io().execute(() -> {
            String done;
            try {
                if (Files.exists(target.resolve(BatteryPlan.FILE))) {
                    throw new InputException(target, "already holds a battery (plan.json); choose another folder");
                }
                Folders.copy(f.dir(), target);
                BatteryResults.collect(f.plan(), target).write(target);
                done = "saved to " + target;
            } catch (InputException | IOException | RuntimeException e) {
                done = "could not save: " + e.getMessage();
            }
            String text = done;
            SwingUtilities.invokeLater(() -> status.setText(text));
        });
    }

    /** Close, or the close box: a battery still going is stopped first and the window closes when it has. */
    void requestClose() {
        if (batteryRunning()) {
            closeWhenDone = true;
            cancel("window closed");
            return;
        }
        timer.stop();
        background.close();
        dispose();
        if (finished != null && finished.dir() != null) {
            Folders.deleteLater(context.io(), finished.dir());
        }
        context.onExit().run();
    }

    private static JButton button(String name, String text) {
        JButton b = new JButton(text);
        b.setName(name);
        return b;
    }

    private static JLabel label(String name) {
        JLabel l = new JLabel(" ");
        l.setName(name);
        return l;
    }
}
