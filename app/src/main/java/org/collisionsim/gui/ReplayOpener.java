package org.collisionsim.gui;

import java.awt.Component;
import java.awt.Dialog;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.function.Consumer;
import javax.swing.JFileChooser;
import javax.swing.SwingUtilities;
import org.collisionsim.api.InputException;
import org.collisionsim.report.ResultsReader;

/**
 * Opens the replay of a results folder: picked in a folder chooser (the configuration dialog's and the main
 * window's Replay…) or named ({@code gui --replay DIR}). The folder is read off the event thread; a bad one is
 * the reader's one line, handed to whoever asked.
 */
final class ReplayOpener {

    private final DesktopContext context;
    private final ResultsReader reader = new ResultsReader();

    ReplayOpener(DesktopContext context) {
        this.context = context;
    }

    /** Asks for a results folder and opens its replay; a bad folder's message goes to {@code failed}. */
    void choose(Component parent, Consumer<String> failed) {
        Path start = Files.isDirectory(context.resultsDir()) ? context.resultsDir() : Path.of(".");
        JFileChooser chooser = new JFileChooser(start.toFile());
        chooser.setDialogTitle("Replay a results folder");
        chooser.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        if (chooser.showOpenDialog(parent) == JFileChooser.APPROVE_OPTION) {
            Path dir = chooser.getSelectedFile().toPath();
            context.io().execute(() -> {
                try {
                    ResultsReader.Folder folder = reader.read(dir);
                    SwingUtilities.invokeLater(() -> show(folder, () -> { }));
                } catch (InputException e) {
                    SwingUtilities.invokeLater(() -> failed.accept(e.getMessage()));
                } catch (RuntimeException e) {
                    SwingUtilities.invokeLater(() -> failed.accept(dir + ": cannot replay: " + e));
                }
            });
        }
    }

    /** Reads {@code dir} on the calling thread (not the event thread), then opens its replay. */
    void open(Path dir, Runnable onClose) throws InputException {
        ResultsReader.Folder folder = reader.read(dir);
        SwingUtilities.invokeLater(() -> show(folder, onClose));
    }

    /** The replay window, usable while the configuration dialog (modal) is up. */
    ReplayWindow show(ResultsReader.Folder folder, Runnable onClose) {
        XyzTiles tiles = XyzTiles.create(DesktopSettings.load(context.prefs()).tileUrl(), context.tileCacheDir());
        ReplayWindow w = new ReplayWindow(folder, tiles, onClose);
        w.setModalExclusionType(Dialog.ModalExclusionType.APPLICATION_EXCLUDE);
        w.setVisible(true);
        return w;
    }
}
