package org.collisionsim.battery;

import java.util.ArrayList;
import java.util.List;
import org.collisionsim.experiment.RunControl;

/**
 * Stops a battery from any thread (the desktop's Cancel): no further run starts, and every run under way is
 * stopped through its {@link RunControl}, as closing the desktop's window stops a run (every drone lands, every
 * vehicle stops). A run stopped so is no result of the battery: it counts as missing, so the report shows what
 * finished and {@code battery-resume} flies the rest.
 */
public final class BatteryStop {

    private final List<RunControl> running = new ArrayList<>();
    private String reason;

    /** Stops the battery; later calls keep the first reason. */
    public synchronized void stop(String why) {
        if (reason == null) {
            reason = why;
            running.forEach(c -> c.stop(why));
        }
    }

    public synchronized boolean stopped() {
        return reason != null;
    }

    /** The reason given to {@link #stop}, or null. */
    public synchronized String reason() {
        return reason;
    }

    /** The control of a run about to start, or null when the battery was stopped before it. */
    synchronized RunControl begin() {
        if (reason != null) {
            return null;
        }
        RunControl c = RunControl.automatic();
        running.add(c);
        return c;
    }

    synchronized void end(RunControl c) {
        running.remove(c);
    }
}
