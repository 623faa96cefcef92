package org.collisionsim.gui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.GridLayout;
import java.awt.Window;
import java.io.IOException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Predicate;
import javax.swing.JButton;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JTextField;
import org.collisionsim.api.InputException;
import org.collisionsim.api.Parameter;

/**
 * The protocol dialog (thesis fig. 26): every parameter of the chosen plug-in (as {@code collisionsim protocols}
 * lists it) and the medium's keys, in the thesis' four groups, each with its unit, default and range. The values
 * are checked by the plug-in's own loader, the one of {@code --protocol-config} (through a temporary file); its
 * one-line message shows under the form and OK waits until they pass. Load and Save read and write a properties
 * file; Reset puts the defaults back.
 */
final class ProtocolDialog extends CheckedDialog<Map<String, String>, ProtocolDialog.Result> {

    /** What OK hands back: every parameter's value, checked. */
    record Result(Map<String, String> values) {
    }

    private record Group(String title, Predicate<String> keys) {
    }

    private static final List<Group> GROUPS = List.of(
            new Group("1. Beacons", k -> k.startsWith("beacon.")),
            new Group("2. Collision check", k -> k.startsWith("collision.")),
            new Group("3. Risk of collision and avoidance", k -> !k.startsWith("beacon.") && !k.startsWith("collision.")));

    private final SettingsCheck checker;
    private final SettingsCheck.ProtocolChoice protocol;
    private final Map<String, JTextField> fields = new LinkedHashMap<>();

    /** @param protocol the plug-in, with the values to show (its defaults where it has none) */
    ProtocolDialog(Window owner, SettingsCheck.ProtocolChoice protocol, SettingsCheck checker) {
        super(owner, "CollisionSimulator — protocol " + protocol.name(), "protocol");
        this.checker = checker;
        this.protocol = protocol;

        JPanel groups = new JPanel(new GridLayout(0, 2, 6, 6));
        for (Group g : GROUPS) {
            Form form = new Form(g == GROUPS.get(GROUPS.size() - 1) && !SettingsCheck.THESIS.equals(protocol.name())
                    ? GROUPS.size() + ". " + protocol.name() : g.title());
            boolean any = false;
            for (Parameter p : protocol.parameters()) {
                if (g.keys().test(p.key())) {
                    JTextField f = Form.field("protocol." + p.key(),
                            protocol.values().getOrDefault(p.key(), p.defaultValue()), 10);
                    f.setToolTipText(p.description() + " (" + p.range() + ", default " + p.defaultValue() + ")");
                    Form.onEdit(f, this::recheck);
                    fields.put(p.key(), f);
                    form.row(p.key(), f, new JLabel((p.unit().isEmpty() ? "" : p.unit() + "   ") + "("
                            + p.defaultValue() + ")"));
                    any = true;
                }
            }
            if (any) {
                JPanel holder = new JPanel(new BorderLayout());
                holder.add(form, BorderLayout.NORTH);
                groups.add(holder);
            }
        }

        JButton load = button("protocol.load", "Load…");
        load.addActionListener(e -> load());
        JButton save = button("protocol.save", "Save…");
        save.addActionListener(e -> save());
        JButton reset = button("protocol.reset", "Reset to defaults");
        reset.addActionListener(e -> fill(protocol.defaults()));
        JButton cancel = button("protocol.cancel", "Cancel");
        cancel.addActionListener(e -> dispose());
        JPanel left = new JPanel(new FlowLayout(FlowLayout.LEFT));
        left.add(load);
        left.add(save);
        left.add(reset);
        JPanel right = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        right.add(cancel);
        right.add(ok);
        JPanel buttons = new JPanel(new BorderLayout());
        buttons.add(left, BorderLayout.WEST);
        buttons.add(right, BorderLayout.EAST);
        layOut(groups, buttons);
        recheck();
    }

    @Override
    protected Result accept(Map<String, String> checked) {
        return new Result(checked);
    }

    Map<String, String> values() {
        Map<String, String> m = new LinkedHashMap<>();
        fields.forEach((k, f) -> m.put(k, f.getText()));
        return m;
    }

    private void fill(Map<String, String> values) {
        values.forEach((k, v) -> {
            JTextField f = fields.get(k);
            if (f != null) {
                f.setText(v);
            }
        });
    }

    private void recheck() {
        checking();
        SettingsCheck.ProtocolChoice typed = protocol.with(values());
        background.submit(() -> checker.protocol(typed), this::passed, this::failed);
    }

    private void load() {
        JFileChooser chooser = new JFileChooser("config");
        if (chooser.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
            Path file = chooser.getSelectedFile().toPath();
            background.submit(() -> checker.protocolFile(protocol, file), this::fill, this::failed);
        }
    }

    private void save() {
        JFileChooser chooser = new JFileChooser("config");
        if (chooser.showSaveDialog(this) == JFileChooser.APPROVE_OPTION) {
            Path file = chooser.getSelectedFile().toPath();
            SettingsCheck.ProtocolChoice typed = protocol.with(values());
            background.submit(() -> {
                Map<String, String> checked = checker.protocol(typed);
                try {
                    typed.write(file, "Parameters of protocol " + typed.name() + ", saved by the desktop");
                } catch (IOException e) {
                    throw new InputException(file, "cannot write: " + e.getMessage());
                }
                return checked;
            }, checked -> message.setText("saved to " + file), this::failed);
        }
    }

    private static JButton button(String name, String text) {
        JButton b = new JButton(text);
        b.setName(name);
        return b;
    }
}
