package org.collisionsim.testkit;

import java.time.Duration;
import java.util.PriorityQueue;
import org.collisionsim.api.Timer;

/**
 * Simulation time that moves only when the test says so. Tasks due by then run in time order (those due at the same
 * time in the order they were scheduled), each with the clock set to its own time, as the engine's event loop runs
 * them; a task may schedule more.
 */
public final class ManualClock {

    private final PriorityQueue<Task> due = new PriorityQueue<>();
    private long nowNanos;
    private long scheduled;

    /** Nanoseconds since the start of the run. */
    public long nowNanos() {
        return nowNanos;
    }

    /** Moves the clock on by {@code step}, running every task due until then. */
    public void advance(Duration step) {
        if (step.isNegative()) {
            throw new IllegalArgumentException("the clock only moves forward: " + step);
        }
        advanceTo(nowNanos + step.toNanos());
    }

    /** Moves the clock to {@code timeNanos} (not backwards), running every task due until then. */
    public void advanceTo(long timeNanos) {
        if (timeNanos < nowNanos) {
            throw new IllegalArgumentException("the clock only moves forward: " + timeNanos + " < " + nowNanos);
        }
        while (!due.isEmpty() && due.peek().atNanos <= timeNanos) {
            Task t = due.poll();
            nowNanos = t.atNanos;
            if (!t.cancelled) {
                if (t.periodNanos > 0) {
                    t.atNanos += t.periodNanos;
                    t.order = scheduled++;
                    due.add(t);
                }
                t.run.run();
            }
        }
        nowNanos = timeNanos;
    }

    /** Runs {@code task} once, {@code delay} from now (zero: at the next advance, never inline). */
    public Timer after(Duration delay, Runnable task) {
        return schedule(nowNanos + nonNegative(delay), 0, task);
    }

    /** Runs {@code task} every {@code period}, the first time at the next advance, until cancelled. */
    public Timer every(Duration period, Runnable task) {
        if (period.isZero() || period.isNegative()) {
            throw new IllegalArgumentException("a period must be positive: " + period);
        }
        return schedule(nowNanos, period.toNanos(), task);
    }

    private static long nonNegative(Duration d) {
        if (d.isNegative()) {
            throw new IllegalArgumentException("a delay must not be negative: " + d);
        }
        return d.toNanos();
    }

    private Timer schedule(long atNanos, long periodNanos, Runnable run) {
        Task t = new Task(atNanos, periodNanos, scheduled++, run);
        due.add(t);
        return () -> t.cancelled = true;
    }

    private static final class Task implements Comparable<Task> {
        long atNanos;
        final long periodNanos;
        long order;
        final Runnable run;
        boolean cancelled;

        Task(long atNanos, long periodNanos, long order, Runnable run) {
            this.atNanos = atNanos;
            this.periodNanos = periodNanos;
            this.order = order;
            this.run = run;
        }

        @Override
        public int compareTo(Task o) {
            int c = Long.compare(atNanos, o.atNanos);
            return c != 0 ? c : Long.compare(order, o.order);
        }
    }
}
