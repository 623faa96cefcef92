package org.collisionsim.experiment;

import org.collisionsim.report.RunResult;

/** What a run reports while it goes: the CLI prints it, the GUI shows it. Called from any thread. */
public interface ExperimentListener {

    void phase(Phase phase, double simS);

    void waypointReached(int droneId, int seq, double simS);

    /** Anything else worth a line: a drone that landed, a warning, the reason of an abort. */
    void event(String text, double simS);

    /** Before the vehicles start: what the run is (missions, speeds, configuration). */
    default void runStarted(RunInfo info) {
    }

    /** Simulated milliseconds between two {@link #snapshot} calls; 0 (the default) asks for none. */
    default long snapshotPeriodMs() {
        return 0;
    }

    /** The whole run now, every {@link #snapshotPeriodMs()} of simulated time, on an engine thread. */
    default void snapshot(FleetSnapshot snapshot) {
    }

    /** The run's results, once built (before they are written). */
    default void finished(RunResult result) {
    }

    ExperimentListener SILENT = new ExperimentListener() {
        @Override
        public void phase(Phase phase, double simS) {
        }

        @Override
        public void waypointReached(int droneId, int seq, double simS) {
        }

        @Override
        public void event(String text, double simS) {
        }
    };
}
