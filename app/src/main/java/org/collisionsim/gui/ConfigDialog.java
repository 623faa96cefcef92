package org.collisionsim.gui;

import java.awt.FlowLayout;
import java.awt.Window;
import java.io.File;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import javax.swing.BoxLayout;
import javax.swing.ButtonGroup;
import javax.swing.DefaultComboBoxModel;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JRadioButton;
import javax.swing.JTextField;

/**
 * The configuration dialog (thesis fig. 3): vehicles and missions, the host the drones talk to, the display's
 * refresh, the protocol on or off, the link model, and the flight values of the command line. Every edit is
 * checked in the background with the command line's loaders; OK is disabled while anything is invalid, OK pressed
 * while a check is still running closes the dialog once it passes, and the one-line message shows under the form.
 */
final class ConfigDialog extends CheckedDialog<SettingsCheck.Checked, ConfigDialog.Result> {

    /** What OK hands back: the values as typed and the run they make. */
    record Result(DesktopSettings settings, SettingsCheck.Checked checked) {
    }

    private final SettingsCheck checker;
    private final DesktopSettings initial;

    private final JRadioButton emulated = radio("backend.emulated", "Built-in emulator");
    private final JRadioButton sitl = radio("backend.sitl", "ArduCopter SITL binary");
    private final JRadioButton vagrant = radio("backend.vagrant", "Vagrant VM folder");
    private final JTextField sitlBinary;
    private final JTextField vmFolder;
    private final JButton browseVm;
    private final JRadioButton byFolder = radio("missions.folder", "Scenario folder");
    private final JRadioButton byFiles = radio("missions.files", "Mission file(s)");
    private final JTextField scenarioFolder;
    private final JTextField missionFiles;
    private final JTextField speedsFile;
    private final JComboBox<String> drones = new JComboBox<>();
    private final JTextField host;
    private final JTextField port;
    private final JTextField refreshMs;
    private final JTextField minRedrawPx;
    private final JTextField tileUrl;
    private final JCheckBox protocolOn = new JCheckBox("Use a collision avoidance protocol");
    private final JComboBox<String> protocolName = new JComboBox<>();
    private final JComboBox<String> link = new JComboBox<>(new String[] {"unrestricted", "fixed", "80211a", "csma",
            "csma:logdistance", "ns3"});
    private final JTextField fixedRangeM;
    private final JTextField minAltitudeM;
    private final JTextField speedup;
    private final JTextField seed;

    private final JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT));
    private boolean updatingDrones;
    private boolean batteryAsked;
    private boolean updatingProtocols;
    /** The scenario the drop-down's drones were offered for: another one offers all of its drones. */
    private String dronesOfferedFor;

    ConfigDialog(Window owner, DesktopSettings initial, SettingsCheck checker) {
        super(owner, "CollisionSimulator — configuration", "config");
        this.checker = checker;
        this.initial = initial;
        sitlBinary = Form.field("sitlBinary", initial.sitlBinary(), 28);
        vmFolder = Form.field("vmFolder", initial.vmFolder(), 28);
        browseVm = browse("browse.vm", vmFolder, JFileChooser.DIRECTORIES_ONLY, false);
        scenarioFolder = Form.field("scenarioFolder", initial.scenarioFolder(), 28);
        missionFiles = Form.field("missionFiles", String.join(File.pathSeparator, initial.missionFiles()), 28);
        speedsFile = Form.field("speedsFile", initial.speedsFile(), 28);
        host = Form.field("host", initial.host(), 14);
        port = Form.field("port", initial.port(), 6);
        refreshMs = Form.field("refreshMs", initial.refreshMs(), 6);
        minRedrawPx = Form.field("minRedrawPx", initial.minRedrawPx(), 6);
        tileUrl = Form.field("tileUrl", initial.tileUrl(), 28);
        fixedRangeM = Form.field("fixedRangeM", initial.fixedRangeM(), 6);
        minAltitudeM = Form.field("minAltitudeM", initial.minAltitudeM(), 6);
        speedup = Form.field("speedup", initial.speedup(), 6);
        seed = Form.field("seed", initial.seed(), 10);
        drones.setName("drones");
        protocolOn.setName("protocolOn");
        protocolName.setName("protocolName");
        protocolName.setModel(new DefaultComboBoxModel<>(new String[] {initial.protocolName()}));
        link.setName("link");

        ButtonGroup backends = new ButtonGroup();
        backends.add(emulated);
        backends.add(sitl);
        backends.add(vagrant);
        (switch (initial.backend()) {
            case "sitl" -> sitl;
            case SettingsCheck.VAGRANT -> vagrant;
            default -> emulated;
        }).setSelected(true);
        ButtonGroup sources = new ButtonGroup();
        sources.add(byFolder);
        sources.add(byFiles);
        (initial.missionFiles().isEmpty() ? byFolder : byFiles).setSelected(true);
        drones.setModel(new DefaultComboBoxModel<>(new String[] {initial.drones()}));
        protocolOn.setSelected(initial.protocolOn());
        link.setSelectedItem(initial.link());

        JPanel form = new JPanel();
        form.setLayout(new BoxLayout(form, BoxLayout.Y_AXIS));
        form.add(new Form("1. Vehicles and missions")
                .row("", emulated, null)
                .row("", sitl, null)
                .row("   binary", sitlBinary, browse("browse.sitl", sitlBinary, JFileChooser.FILES_ONLY, false))
                .row("", vagrant, null)
                .row("   folder", vmFolder, browseVm)
                .row("", byFolder, null)
                .row("   folder", scenarioFolder, browse("browse.folder", scenarioFolder,
                        JFileChooser.DIRECTORIES_ONLY, false))
                .row("", byFiles, null)
                .row("   missions", missionFiles, browse("browse.missions", missionFiles, JFileChooser.FILES_ONLY,
                        true))
                .row("   speeds", speedsFile, browse("browse.speeds", speedsFile, JFileChooser.FILES_ONLY, false))
                .row("Number of drones", drones, null));
        form.add(new Form("2. Controller's MAVLink address (where SITL and the VMs send)")
                .row("IP address", host, null)
                .row("UDP port", port, new JLabel("0: any free")));

        form.add(new Form("3. Display")
                .row("Refresh period", refreshMs, new JLabel("ms"))
                .row("Minimum redraw", minRedrawPx, new JLabel("px"))
                .row("Map tiles (XYZ URL)", tileUrl, null));
        form.add(new Form("4. Protocol").wide(protocolOn).row("Plug-in", protocolName, null));
        form.add(new Form("5. Link model and flight")
                .row("Link model", link, null)
                .row("Fixed range", fixedRangeM, new JLabel("m"))
                .row("Minimum altitude", minAltitudeM, new JLabel("m"))
                .row("Speed-up", speedup, new JLabel("×"))
                .row("Seed", seed, null));

        JButton cancel = new JButton("Cancel");
        cancel.setName("cancel");
        cancel.addActionListener(e -> dispose());
        JButton battery = new JButton("Battery…");
        battery.setName("battery");
        battery.setToolTipText("A folder of scenarios with and without avoidance, as `battery` flies it");
        battery.addActionListener(e -> {
            batteryAsked = true;
            dispose();
        });
        buttons.add(battery);
        buttons.add(cancel);
        buttons.add(ok);
        layOut(form, buttons);

        for (JTextField f : List.of(sitlBinary, vmFolder, scenarioFolder, missionFiles, speedsFile, host, port, refreshMs,
                minRedrawPx, tileUrl, fixedRangeM, minAltitudeM, speedup, seed)) {
            Form.onEdit(f, this::recheck);
        }
        for (JRadioButton b : List.of(emulated, sitl, vagrant, byFolder, byFiles)) {
            b.addActionListener(e -> recheck());
        }
        protocolOn.addActionListener(e -> recheck());
        link.addActionListener(e -> recheck());
        protocolName.addActionListener(e -> {
            if (!updatingProtocols) {
                recheck();
            }
        });
        drones.addActionListener(e -> {
            if (!updatingDrones && checkedNow() != null) {
                passed(checkedNow().withDrones(selectedDrones()));
            }
        });
        recheck();
    }

    /** Adds Replay…: a results folder replayed beside this dialog; a bad folder's line shows under the form. */
    ConfigDialog withReplay(ReplayOpener opener) {
        JButton replay = new JButton("Replay…");
        replay.setName("replay");
        replay.addActionListener(e -> opener.choose(this, message::setText));
        buttons.add(replay, 0);
        pack();
        return this;
    }

    @Override
    protected Result accept(SettingsCheck.Checked checked) {
        return new Result(settings(), checked);
    }

    /** Whether the dialog was left for a battery (its Battery… button). */
    boolean batteryAsked() {
        return batteryAsked;
    }

    private int selectedDrones() {
        return Integer.parseInt((String) drones.getSelectedItem());
    }

    DesktopSettings settings() {
        boolean files = byFiles.isSelected();
        String n = (String) drones.getSelectedItem();
        return new DesktopSettings(emulated.isSelected() ? "emulated" : sitl.isSelected() ? "sitl"
                : SettingsCheck.VAGRANT,
                sitlBinary.getText(), vmFolder.getText(), scenarioFolder.getText(),
                files ? splitFiles(missionFiles.getText()) : List.of(), speedsFile.getText(),
                n == null ? "" : n, host.getText(), port.getText(), refreshMs.getText(), minRedrawPx.getText(),
                protocolOn.isSelected(), (String) link.getSelectedItem(), fixedRangeM.getText(),
                minAltitudeM.getText(), speedup.getText(), seed.getText(), tileUrl.getText(), initial.protocol(),
                initial.automatic(), protocolName());
    }

    private static List<String> splitFiles(String text) {
        List<String> out = new ArrayList<>();
        for (String s : text.split(File.pathSeparator)) {
            if (!s.isBlank()) {
                out.add(s.strip());
            }
        }
        return out;
    }

    private void recheck() {
        sitlBinary.setEnabled(sitl.isSelected());
        vmFolder.setEnabled(vagrant.isSelected());
        browseVm.setEnabled(vagrant.isSelected());
        protocolName.setEnabled(protocolOn.isSelected());
        scenarioFolder.setEnabled(byFolder.isSelected());
        missionFiles.setEnabled(byFiles.isSelected());
        speedsFile.setEnabled(byFiles.isSelected());
        fixedRangeM.setEnabled("fixed".equals(link.getSelectedItem()));
        checking();
        DesktopSettings s = settings();
        background.submit(() -> checker.check(withOneDrone(s)), checked -> {
            offerDrones(checked.maxDrones(), s.drones(), scenarioSource(s));
            offerProtocols(checked.protocols(), checked.protocol().name());
            passed(checked.withDrones(selectedDrones()));
        }, this::failed);
    }

    /** Checked with one drone, so a drop-down value above a new scenario's count is not an error. */
    private static DesktopSettings withOneDrone(DesktopSettings s) {
        return new DesktopSettings(s.backend(), s.sitlBinary(), s.vmFolder(), s.scenarioFolder(), s.missionFiles(),
                s.speedsFile(), "1", s.host(), s.port(), s.refreshMs(), s.minRedrawPx(), s.protocolOn(), s.link(),
                s.fixedRangeM(), s.minAltitudeM(), s.speedup(), s.seed(), s.tileUrl(), s.protocol(), s.automatic(),
                s.protocolName());
    }

    /** What names the scenario: its folder, or its mission files and speeds file. */
    private static String scenarioSource(DesktopSettings s) {
        return s.missionFiles().isEmpty() ? s.scenarioFolder().strip()
                : String.join(File.pathSeparator, s.missionFiles()) + File.pathSeparator + s.speedsFile().strip();
    }

    /** 1..max; the wanted count while the scenario stays the one it was chosen for, else all of them. */
    private void offerDrones(int max, String wanted, String source) {
        boolean sameScenario = dronesOfferedFor == null || dronesOfferedFor.equals(source);
        dronesOfferedFor = source;
        updatingDrones = true;
        try {
            String[] items = new String[max];
            for (int i = 0; i < max; i++) {
                items[i] = Integer.toString(i + 1);
            }
            drones.setModel(new DefaultComboBoxModel<>(items));
            boolean known = Arrays.asList(items).contains(wanted);
            drones.setSelectedItem(known && sameScenario ? wanted : items[max - 1]);
        } finally {
            updatingDrones = false;
        }
    }

    /** Every plug-in the engine finds; the chosen one stays chosen. */
    private void offerProtocols(List<String> names, String chosen) {
        updatingProtocols = true;
        try {
            protocolName.setModel(new DefaultComboBoxModel<>(names.toArray(new String[0])));
            protocolName.setSelectedItem(chosen);
        } finally {
            updatingProtocols = false;
        }
    }

    private String protocolName() {
        String n = (String) protocolName.getSelectedItem();
        return n != null ? n : initial.protocolName();
    }

    private static JRadioButton radio(String name, String text) {
        JRadioButton b = new JRadioButton(text);
        b.setName(name);
        return b;
    }

    private JButton browse(String name, JTextField target, int mode, boolean multiple) {
        JButton b = new JButton("…");
        b.setName(name);
        b.addActionListener(e -> {
            JFileChooser chooser = new JFileChooser(target.getText().isBlank() ? "." : target.getText());
            chooser.setFileSelectionMode(mode);
            chooser.setMultiSelectionEnabled(multiple);
            if (chooser.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
                File[] picked = multiple ? chooser.getSelectedFiles() : new File[] {chooser.getSelectedFile()};
                target.setText(String.join(File.pathSeparator, Arrays.stream(picked).map(File::getPath).toList()));
            }
        });
        return b;
    }
}
