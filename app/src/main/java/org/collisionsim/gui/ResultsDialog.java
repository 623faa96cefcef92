package org.collisionsim.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.Font;
import java.awt.Window;
import java.io.File;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ExecutorService;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTabbedPane;
import javax.swing.JTable;
import javax.swing.JTextArea;
import javax.swing.SwingUtilities;
import javax.swing.table.DefaultTableModel;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.report.CollisionRecord;
import org.collisionsim.api.DroneStats;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.ProtocolStates;
import org.collisionsim.report.ReportWriter;
import org.collisionsim.report.RunPlots;
import org.collisionsim.report.RunResult;
import org.collisionsim.report.SummaryText;
import org.jfree.chart.ChartPanel;
import org.jfree.chart.JFreeChart;

/**
 * The results dialog (fig. 8): per drone its flight time and time in each protocol state, risks solved; the
 * collisions, the beacons; the plots of figs. 28–29. Save writes the results folder `run` writes (through
 * {@link ReportWriter}), on a worker thread; Discard closes it.
 */
final class ResultsDialog extends JDialog {

    private final RunResult result;
    private final Map<Integer, List<GeoPoint>> missions;
    private final ExecutorService io;
    private final JLabel status = new JLabel(" ");
    private final JTabbedPane tabs = new JTabbedPane();
    private final List<JFreeChart> charts = new ArrayList<>();
    private Map<Integer, List<ProtocolStates.Change>> states = Map.of();

    ResultsDialog(Window owner, RunResult result, Map<Integer, List<GeoPoint>> missions, Path suggestedDir,
                  ExecutorService io) {
        super(owner, "Test results — " + result.scenario(), ModalityType.MODELESS);
        setName("results");
        this.result = result;
        this.missions = missions;
        this.io = io;
        status.setName("results.status");

        JLabel headline = new JLabel(headline(result));
        headline.setName("results.headline");
        headline.setFont(headline.getFont().deriveFont(Font.BOLD, 14f));
        headline.setBorder(BorderFactory.createEmptyBorder(6, 8, 6, 8));
        if (!"completed".equals(result.outcome())) {
            headline.setForeground(new Color(0xB00020));
        }

        JPanel summary = new JPanel(new BorderLayout(4, 4));
        JTable table = new JTable(droneTable(result));
        table.setName("results.table");
        table.setEnabled(false);
        JScrollPane tableScroll = new JScrollPane(table);
        tableScroll.setPreferredSize(new Dimension(1000, 40 + 22 * result.drones().size()));
        summary.add(tableScroll, BorderLayout.NORTH);
        JTextArea text = new JTextArea(SummaryText.format(result));
        text.setName("results.text");
        text.setEditable(false);
        text.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 12));
        summary.add(new JScrollPane(text), BorderLayout.CENTER);
        tabs.addTab("Summary", summary);
        RunPlots plots = new RunPlots();
        addChart("Distance from start", plots.distance(result));
        addChart("Speed", plots.speed(result));
        tabs.setName("results.tabs");

        JButton save = new JButton("Save results…");
        save.setName("results.save");
        save.addActionListener(e -> {
            JFileChooser chooser = new JFileChooser(suggestedDir.toAbsolutePath().getParent().toFile());
            chooser.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
            chooser.setSelectedFile(suggestedDir.toAbsolutePath().toFile());
            if (chooser.showSaveDialog(this) == JFileChooser.APPROVE_OPTION) {
                save(chooser.getSelectedFile().toPath());
            }
        });
        JButton png = new JButton("Save plot as PNG…");
        png.setName("results.png");
        png.addActionListener(e -> savePlot());
        JButton discard = new JButton("Discard");
        discard.setName("results.discard");
        discard.addActionListener(e -> dispose());
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        buttons.add(png);
        buttons.add(save);
        buttons.add(discard);
        JPanel south = new JPanel(new BorderLayout());
        status.setBorder(BorderFactory.createEmptyBorder(0, 8, 0, 8));
        south.add(status, BorderLayout.CENTER);
        south.add(buttons, BorderLayout.EAST);

        add(headline, BorderLayout.NORTH);
        add(tabs, BorderLayout.CENTER);
        add(south, BorderLayout.SOUTH);
        setSize(1100, 640);
        setLocationRelativeTo(owner);
    }

    /** Save also writes these protocol states (protocol-states.csv, for the replay). */
    void alsoSave(Map<Integer, List<ProtocolStates.Change>> changes) {
        states = changes;
    }

    /** Shows the tab with this title (the screenshot command). */
    void showTab(int index) {
        tabs.setSelectedIndex(index);
    }

    /** Writes the results folder off the event thread; the status line says when it is done. */
    void save(Path dir) {
        status.setText("saving to " + dir + " …");
        Map<Integer, List<ProtocolStates.Change>> changes = states;
        io.execute(() -> {
            String done;
            try {
                new ReportWriter().write(result, missions, dir);
                if (!changes.isEmpty()) {
                    ProtocolStates.write(changes, dir);
                }
                done = "saved to " + dir;
            } catch (IOException | RuntimeException e) {
                done = "could not save: " + e.getMessage();
            }
            String message = done;
            SwingUtilities.invokeLater(() -> status.setText(message));
        });
    }

    private void savePlot() {
        int i = tabs.getSelectedIndex() - 1;
        JFreeChart chart = charts.get(Math.max(0, i));
        JFileChooser chooser = new JFileChooser();
        chooser.setSelectedFile(new File(i == 1 ? RunPlots.SPEED_PNG : RunPlots.DISTANCE_PNG));
        if (chooser.showSaveDialog(this) == JFileChooser.APPROVE_OPTION) {
            Path file = chooser.getSelectedFile().toPath();
            io.execute(() -> {
                String done;
                try {
                    RunPlots.writePng(chart, file);
                    done = "plot saved to " + file;
                } catch (IOException | RuntimeException e) {
                    done = "could not save the plot: " + e.getMessage();
                }
                String message = done;
                SwingUtilities.invokeLater(() -> status.setText(message));
            });
        }
    }

    private void addChart(String title, JFreeChart chart) {
        charts.add(chart);
        ChartPanel panel = new ChartPanel(chart);
        panel.setName("results.chart." + charts.size());
        tabs.addTab(title, panel);
    }

    private static String headline(RunResult r) {
        StringBuilder s = new StringBuilder(String.format(Locale.ROOT, "<html>%s: %s, protocol %s, test %.1f s",
                r.scenario(), r.outcome(), r.protocol(), r.testDurationS()));
        if (r.abortReason() != null) {
            s.append(" (").append(r.abortReason()).append(')');
        }
        for (CollisionRecord c : r.collisions()) {
            s.append(String.format(Locale.ROOT, "; collision of drones %d and %d at %.1f s", c.droneA(), c.droneB(),
                    c.timeS()));
        }
        if (!Double.isNaN(r.minSeparationM())) {
            s.append("; minimum separation ").append(r.separations().brief());
        }
        // receptions, not datagrams, add up (as in summary.txt)
        s.append(String.format(Locale.ROOT, "<br>beacons %d sent; receptions %d delivered, %d lost",
                r.beacons().sent(), r.beacons().delivered(), r.beacons().lostByModel()));
        if (r.pacing() != null) {
            s.append("<br>pacing: ").append(r.pacing().describe());
        }
        for (String w : r.warnings()) {
            s.append("<br>warning: ").append(w.replace("&", "&amp;").replace("<", "&lt;"));
        }
        return s.append("</html>").toString();
    }

    private static DefaultTableModel droneTable(RunResult r) {
        Set<String> states = new LinkedHashSet<>();
        r.drones().forEach(d -> states.addAll(d.stateTimesS().keySet()));
        // whatever the protocol plug-in counted, besides the risks solved every protocol reports
        Set<String> counters = new LinkedHashSet<>();
        r.drones().forEach(d -> counters.addAll(d.counters().keySet()));
        counters.remove(DroneStats.RISKS_SOLVED);
        List<String> columns = new ArrayList<>(List.of("Drone", "Speed (m/s)", "Flight time (s)"));
        states.forEach(s -> columns.add(label(s) + " (s)"));
        columns.add("Risks solved");
        columns.addAll(counters);
        columns.addAll(List.of("Waypoints", "Landed"));
        DefaultTableModel m = new DefaultTableModel(columns.toArray(), 0);
        for (DroneResult d : r.drones()) {
            List<Object> row = new ArrayList<>(List.of(d.id(), fmt(d.speedMps()), fmt(d.flightTimeS())));
            states.forEach(s -> row.add(fmt(d.stateTimesS().getOrDefault(s, 0.0))));
            row.add(d.risksSolved());
            counters.forEach(c -> row.add(d.counters().getOrDefault(c, 0L)));
            row.addAll(List.of(d.waypointsReached(), d.landed() ? "yes"
                    : d.emergencyLanded() ? "emergency" : "no"));
            m.addRow(row.toArray());
        }
        return m;
    }

    /** STAND_STILL as "Stand still". */
    private static String label(String state) {
        String s = state.replace('_', ' ').toLowerCase(Locale.ROOT);
        return Character.toUpperCase(s.charAt(0)) + s.substring(1);
    }

    private static String fmt(double v) {
        return String.format(Locale.ROOT, "%.1f", v);
    }
}
