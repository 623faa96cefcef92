package org.collisionsim.gui;

import java.util.Locale;
import java.util.Queue;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.SwingUtilities;
import org.collisionsim.experiment.ExperimentListener;
import org.collisionsim.experiment.FleetSnapshot;
import org.collisionsim.experiment.Phase;
import org.collisionsim.experiment.RunInfo;
import org.collisionsim.report.RunResult;

/**
 * The engine's listener for the desktop: whatever the engine reports on its threads reaches the event thread in
 * one {@link SwingUtilities#invokeLater} at a time. Lines and phases are delivered in order; snapshots are
 * coalesced, so a busy event thread only ever sees the newest and the engine never waits for Swing.
 */
final class SwingRelay implements ExperimentListener {

    /** What the desktop does with the run's news, on the event thread. */
    interface Sink {
        void runStarted(RunInfo info);

        void phase(Phase phase, double simS);

        void line(String text);

        void snapshot(FleetSnapshot snapshot);

        void finished(RunResult result);
    }

    private final Sink sink;
    private final long snapshotPeriodMs;
    private final Queue<Runnable> ordered = new ConcurrentLinkedQueue<>();
    private final AtomicReference<FleetSnapshot> newest = new AtomicReference<>();
    private final AtomicBoolean scheduled = new AtomicBoolean();

    /**
     * @param refreshMs wall milliseconds between two pictures
     * @param speedup   simulated seconds per wall second: the engine's period is simulated time
     */
    SwingRelay(Sink sink, int refreshMs, double speedup) {
        this.sink = sink;
        this.snapshotPeriodMs = Math.max(1, Math.round(refreshMs * speedup));
    }

    @Override
    public void runStarted(RunInfo info) {
        post(() -> sink.runStarted(info));
    }

    @Override
    public void phase(Phase phase, double simS) {
        post(() -> {
            sink.line(stamp(simS) + "phase: " + phase.label());
            sink.phase(phase, simS);
        });
    }

    @Override
    public void waypointReached(int droneId, int seq, double simS) {
        post(() -> sink.line(stamp(simS) + "drone " + droneId + ": waypoint " + seq + " reached"));
    }

    @Override
    public void event(String text, double simS) {
        post(() -> sink.line(stamp(simS) + text));
    }

    @Override
    public long snapshotPeriodMs() {
        return snapshotPeriodMs;
    }

    @Override
    public void snapshot(FleetSnapshot snapshot) {
        newest.set(snapshot);
        schedule();
    }

    @Override
    public void finished(RunResult result) {
        post(() -> sink.finished(result));
    }

    private void post(Runnable r) {
        ordered.add(r);
        schedule();
    }

    private void schedule() {
        if (scheduled.compareAndSet(false, true)) {
            SwingUtilities.invokeLater(this::drain);
        }
    }

    /** On the event thread: every queued line and phase, then the newest snapshot (if any came since). */
    private void drain() {
        scheduled.set(false);
        FleetSnapshot s = newest.getAndSet(null);
        if (s != null) {
            sink.snapshot(s);
        }
        Runnable r;
        while ((r = ordered.poll()) != null) {
            r.run();
        }
    }

    private static String stamp(double simS) {
        return String.format(Locale.ROOT, "[%8.1f s] ", simS);
    }
}
