package org.collisionsim.experiment;

import org.collisionsim.report.RunResult;

/** Tells another listener everything; a subclass overrides what it watches too (a meter, a progress display). */
public class ForwardingListener implements ExperimentListener {

    private final ExperimentListener next;

    public ForwardingListener(ExperimentListener next) {
        this.next = next;
    }

    @Override
    public void phase(Phase phase, double simS) {
        next.phase(phase, simS);
    }

    @Override
    public void waypointReached(int droneId, int seq, double simS) {
        next.waypointReached(droneId, seq, simS);
    }

    @Override
    public void event(String text, double simS) {
        next.event(text, simS);
    }

    @Override
    public void runStarted(RunInfo info) {
        next.runStarted(info);
    }

    @Override
    public long snapshotPeriodMs() {
        return next.snapshotPeriodMs();
    }

    @Override
    public void snapshot(FleetSnapshot snapshot) {
        next.snapshot(snapshot);
    }

    @Override
    public void finished(RunResult result) {
        next.finished(result);
    }
}
