package org.collisionsim.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.FlowLayout;
import java.awt.Window;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.DefaultListModel;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JScrollPane;

/**
 * The shutdown progress (fig. 10): every drone lands and every vehicle is stopped; it lists the vehicles as they
 * go and, at the end, warns of every one that did not stop. Closes itself when all went well.
 */
final class ShutdownDialog extends JDialog {

    private final DefaultListModel<String> lines = new DefaultListModel<>();
    private final JProgressBar bar = new JProgressBar();
    private final JLabel status = new JLabel("landing every drone and stopping the vehicles…");
    private final JButton close = new JButton("Close");

    ShutdownDialog(Window owner, Runnable onClose) {
        super(owner, "Shutting down", ModalityType.MODELESS);
        setName("shutdown");
        bar.setIndeterminate(true);
        close.setName("shutdown.close");
        close.setEnabled(false);
        close.addActionListener(e -> {
            dispose();
            onClose.run();
        });
        JList<String> list = new JList<>(lines);
        list.setName("shutdown.list");
        JPanel top = new JPanel(new BorderLayout(4, 4));
        top.setBorder(BorderFactory.createEmptyBorder(8, 8, 4, 8));
        top.add(status, BorderLayout.NORTH);
        top.add(bar, BorderLayout.SOUTH);
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        buttons.add(close);
        add(top, BorderLayout.NORTH);
        add(new JScrollPane(list), BorderLayout.CENTER);
        add(buttons, BorderLayout.SOUTH);
        setSize(520, 300);
        setLocationRelativeTo(owner);
    }

    void line(String text) {
        lines.addElement(text);
    }

    /** The run is over: the vehicles are stopped, but for those {@code warnings} name. */
    void done(List<String> warnings, Runnable onClose) {
        bar.setIndeterminate(false);
        bar.setValue(100);
        if (warnings.isEmpty()) {
            status.setText("every vehicle stopped");
            dispose();
            onClose.run();
            return;
        }
        status.setText(warnings.size() + " warning(s): some vehicles did not stop cleanly");
        status.setForeground(new Color(0xB00020));
        warnings.forEach(w -> lines.addElement("WARNING: " + w));
        close.setEnabled(true);
    }
}
