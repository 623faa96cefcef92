package org.collisionsim.experiment;

/** What a run reports while it goes: the CLI prints it, the GUI shows it. Called from any thread. */
public interface ExperimentListener {

    void phase(Phase phase, double simS);

    void waypointReached(int droneId, int seq, double simS);

    /** Anything else worth a line: a drone that landed, a warning, the reason of an abort. */
    void event(String text, double simS);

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
