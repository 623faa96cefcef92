package org.collisionsim.gui;

import java.time.Duration;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.LongSupplier;
import org.collisionsim.battery.PlannedRun;
import org.collisionsim.battery.RunTask;
import org.collisionsim.experiment.Phase;

/**
 * Where a battery is, told from the workers' threads and read by the window's timer: the runs under way and
 * their phases, the runs finished, and the time left estimated from the pace so far (as the command line's
 * progress bar does): elapsed × runs left / runs finished.
 */
final class BatteryProgress {

    /**
     * What the window shows, at one moment.
     *
     * @param running  the runs under way, each with its phase
     * @param timeLeft null until the first run has finished
     */
    record View(int total, int finished, int notCompleted, List<String> running, Duration elapsed,
                Duration timeLeft) {
    }

    private final int total;
    private final LongSupplier nanoTime;
    private final long startNs;
    private final Map<PlannedRun, Phase> running = new ConcurrentHashMap<>();
    private final AtomicInteger finished = new AtomicInteger();
    private final AtomicInteger notCompleted = new AtomicInteger();

    BatteryProgress(int total, LongSupplier nanoTime) {
        this.total = total;
        this.nanoTime = nanoTime;
        this.startNs = nanoTime.getAsLong();
    }

    void phase(PlannedRun r, Phase p) {
        running.put(r, p);
    }

    void finished(RunTask.Done done) {
        running.remove(done.run());
        if (!done.ok()) {
            notCompleted.incrementAndGet();
        }
        finished.incrementAndGet();
    }

    View view() {
        int done = finished.get();
        Duration elapsed = Duration.ofNanos(nanoTime.getAsLong() - startNs);
        Duration left = done == 0 ? null : elapsed.multipliedBy(total - done).dividedBy(done);
        List<String> now = running.entrySet().stream()
                .sorted(Map.Entry.comparingByKey((a, b) -> Integer.compare(a.index(), b.index())))
                .map(e -> e.getKey().label() + " (" + e.getValue().label() + ")").toList();
        return new View(total, done, notCompleted.get(), now, elapsed, left);
    }

    /** 1 h 02 min, 3 min 05 s, 42 s. */
    static String format(Duration d) {
        long s = Math.max(0, Math.round(d.toMillis() / 1000.0));
        if (s >= 3600) {
            return String.format(Locale.ROOT, "%d h %02d min", s / 3600, s % 3600 / 60);
        }
        return s >= 60 ? String.format(Locale.ROOT, "%d min %02d s", s / 60, s % 60) : s + " s";
    }
}
