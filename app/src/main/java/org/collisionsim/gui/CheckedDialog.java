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
 * the form, OK disabled only while the latest check failed. OK pressed while a check is still running is kept and
 * takes effect when the check passes (on a busy machine a check takes seconds, and an early press must not be
 * lost); a failing check drops it and says why. The configuration and protocol dialogs.
 *
 * @param <C> what a passing check yields
 * @param <R> what OK hands back
 */
abstract class CheckedDialog<C, R> extends JDialog {

    protected final BackgroundCheck<C> background;
    protected final JLabel message = new JLabel(" ");
    protected final JButton ok = new JButton("OK");
    private C lastChecked;
    private boolean okPressed;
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
                close(lastChecked);
            } else {
                okPressed = true;
                message.setText("checking… (OK as soon as the values pass)");
            }
        });
    }

    private void close(C checked) {
        result = accept(checked);
        dispose();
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

    /** What OK would accept now (null while invalid or being checked): the form's values have been checked. */
    C checkedNow() {
        return lastChecked;
    }

    /** A value changed: nothing may be accepted until its check is back; OK pressed now waits for it. */
    protected void checking() {
        lastChecked = null;
        ok.setEnabled(true);
        message.setText(okPressed ? "checking… (OK as soon as the values pass)" : "checking…");
    }

    protected void passed(C checked) {
        lastChecked = checked;
        message.setText(" ");
        ok.setEnabled(true);
        if (okPressed) {
            close(checked);
        }
    }

    protected void failed(String text) {
        lastChecked = null;
        okPressed = false;
        message.setText(text);
        ok.setEnabled(false);
    }
}
