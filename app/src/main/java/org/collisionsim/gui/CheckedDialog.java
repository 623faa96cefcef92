package org.collisionsim.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.Window;
import java.util.Optional;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JPanel;

/**
 * A modal form whose values are checked in the background as they are typed: the check's one-line message under
 * the form, OK enabled only while the latest check passed. The configuration and protocol dialogs.
 *
 * @param <C> what a passing check yields
 * @param <R> what OK hands back
 */
abstract class CheckedDialog<C, R> extends JDialog {

    protected final BackgroundCheck<C> background;
    protected final JLabel message = new JLabel(" ");
    protected final JButton ok = new JButton("OK");
    private C lastChecked;
    private R result;

    CheckedDialog(Window owner, String title, String name) {
        super(owner, title, ModalityType.APPLICATION_MODAL);
        setName(name);
        background = new BackgroundCheck<>(name + "-check");
        message.setName(name.equals("config") ? "message" : name + ".message");
        ok.setName(name.equals("config") ? "ok" : name + ".ok");
        message.setForeground(new Color(0xB00020));
        ok.addActionListener(e -> {
            if (lastChecked != null) {
                result = accept(lastChecked);
                dispose();
            }
        });
    }

    /** What OK hands back for the values that passed. */
    protected abstract R accept(C checked);

    /** The form in the middle, the message and {@code buttons} below. */
    protected void layOut(Component form, JPanel buttons) {
        JPanel south = new JPanel(new BorderLayout());
        message.setBorder(BorderFactory.createEmptyBorder(4, 8, 4, 8));
        south.add(message, BorderLayout.CENTER);
        south.add(buttons, BorderLayout.SOUTH);
        JPanel content = new JPanel(new BorderLayout());
        content.setBorder(BorderFactory.createEmptyBorder(6, 6, 6, 6));
        content.add(form, BorderLayout.CENTER);
        content.add(south, BorderLayout.SOUTH);
        setContentPane(content);
        getRootPane().setDefaultButton(ok);
        pack();
        setLocationRelativeTo(getOwner());
    }

    /** Shows the dialog (modal) and returns what OK accepted, or empty on Cancel. */
    Optional<R> ask() {
        setVisible(true);
        background.close();
        return Optional.ofNullable(result);
    }

    boolean okEnabled() {
        return ok.isEnabled();
    }

    /** What OK would accept now (null while invalid or being checked). */
    C checkedNow() {
        return lastChecked;
    }

    /** A value changed: nothing may be accepted until its check is back. */
    protected void checking() {
        ok.setEnabled(false);
        lastChecked = null;
        message.setText("checking…");
    }

    protected void passed(C checked) {
        lastChecked = checked;
        message.setText(" ");
        ok.setEnabled(true);
    }

    protected void failed(String text) {
        lastChecked = null;
        message.setText(text);
        ok.setEnabled(false);
    }
}
