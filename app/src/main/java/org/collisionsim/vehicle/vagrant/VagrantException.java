package org.collisionsim.vehicle.vagrant;

import java.io.IOException;
import java.nio.file.Path;

/** A vagrant command that failed in a VM folder; the message is one line naming the folder and the command. */
final class VagrantException extends IOException {

    VagrantException(Path folder, String command, String why) {
        super(folder + ": " + command + " failed: " + why);
    }
}
