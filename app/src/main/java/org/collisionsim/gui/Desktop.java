package org.collisionsim.gui;

import com.formdev.flatlaf.FlatLightLaf;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Optional;
import javax.swing.JFrame;
import javax.swing.JOptionPane;
import javax.swing.SwingUtilities;
import org.collisionsim.api.InputException;

/**
 * The researcher's desktop: the configuration dialog, the protocol dialog when the protocol is on, then the main
 * window with its run. Everything here runs on the event thread.
 */
public final class Desktop {

    private final DesktopContext context;
    private final SettingsCheck checker;

    public Desktop(DesktopContext context) {
        this.context = context;
        this.checker = new SettingsCheck(context.env(), context.plugins());
    }

    /** FlatLaf's light look, before the first window. */
    public static void installLook() {
        FlatLightLaf.setup();
    }

    /** Opens the desktop from any thread; {@code scenario} (may be null) pre-fills the configuration. */
    public void launch(Path scenario) {
        SwingUtilities.invokeLater(() -> {
            if (open(scenario).isEmpty()) {
                context.onExit().run();
            }
        });
    }

    /**
     * Opens the replay of a results folder ({@code gui --replay DIR}) from any thread but the event thread; the
     * folder is read first, so a bad one is one line before any window. Closing the replay ends the desktop.
     */
    public void replay(Path dir) throws InputException {
        new ReplayOpener(context).open(dir, context.onExit());
    }

    /** The dialogs, then the main window with its run started (or the battery window); empty when cancelled. */
    Optional<JFrame> open(Path scenario) {
        DesktopSettings settings = DesktopSettings.load(context.prefs());
        if (scenario != null) {
            settings = settings.withScenarioFolder(scenario.toString());
        }
        while (true) {
            ConfigDialog dialog = new ConfigDialog(null, settings, checker).withReplay(new ReplayOpener(context));
            Optional<ConfigDialog.Result> config = dialog.ask();
            if (dialog.batteryAsked()) {
                BatteryWindow battery = new BatteryWindow(context, dialog.settings(), null);
                battery.setVisible(true);
                return Optional.of(battery);
            }
            if (config.isEmpty()) {
                return Optional.empty();
            }
            settings = config.get().settings();
            settings.save(context.prefs());
            SettingsCheck.ProtocolChoice protocol = config.get().checked().protocol();
            if (settings.protocolOn()) {
                Optional<ProtocolDialog.Result> p = new ProtocolDialog(null, protocol.with(settings.protocol()),
                        checker).ask();
                if (p.isEmpty()) {
                    continue; // back to the configuration
                }
                settings = settings.withProtocol(p.get().values());
                settings.save(context.prefs());
                protocol = protocol.with(p.get().values());
            }
            MainWindow window = new MainWindow(context, settings, config.get().checked(), protocol);
            window.setVisible(true);
            try {
                window.start();
            } catch (IOException | InputException e) {
                JOptionPane.showMessageDialog(window, "cannot start: " + e.getMessage());
            }
            return Optional.of(window);
        }
    }
}
