package org.collisionsim.experiment;

import java.io.PrintStream;
import java.util.Locale;

/**
 * One timestamped line per phase, per waypoint reached and per event, in simulated seconds: what {@code run}
 * prints, and each battery run's run.log.
 */
public final class ConsoleProgress implements ExperimentListener {

    private final PrintStream out;
    private final String prefix;

    public ConsoleProgress(PrintStream out, String prefix) {
        this.out = out;
        this.prefix = prefix;
    }

    @Override
    public void phase(Phase phase, double simS) {
        line(simS, "phase: " + phase.label());
    }

    @Override
    public void waypointReached(int droneId, int seq, double simS) {
        line(simS, "drone " + droneId + ": waypoint " + seq + " reached");
    }

    @Override
    public void event(String text, double simS) {
        line(simS, text);
    }

    private void line(double simS, String text) {
        synchronized (out) {
            out.printf(Locale.ROOT, "[%8.1f s] %s%s%n", simS, prefix, text);
        }
    }
}
