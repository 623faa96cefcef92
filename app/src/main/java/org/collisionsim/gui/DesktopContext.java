package org.collisionsim.gui;

import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.ExecutorService;
import java.util.prefs.Preferences;
import org.collisionsim.experiment.ProtocolCatalog;

/**
 * What the desktop's windows share, passed in: where the last values are remembered, config/, the tile cache,
 * the environment (for $ARDUCOPTER_BIN), the protocol plug-ins (those of protocols/ and of --protocol-jar), a
 * worker for file writes, and what to do when the last window closes.
 */
public record DesktopContext(Preferences prefs, Path configDir, Path tileCacheDir, Path resultsDir,
                             Map<String, String> env, ProtocolCatalog plugins, ExecutorService io, Runnable onExit) {
}
