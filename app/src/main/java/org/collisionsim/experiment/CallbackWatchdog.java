package org.collisionsim.experiment;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.time.Duration;
import java.util.Locale;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;

/**
 * Catches a plug-in callback that loops or blocks on the event loop's thread. Plug-ins run inline on that thread, so
 * one that never returns would stop the whole run silently. The verdict is never taken on plain elapsed wall time,
 * which grows when other processes load the machine: a callback that computes is judged on the CPU time its thread
 * consumed, one that waits (sleeping, blocked on a lock, parked) on the wall time it spent waiting. A verdict is kept
 * and the waiting thread interrupted; the run then fails, naming the plug-in ({@link #verdict}). A callback that
 * ignores the interrupt and never returns cannot be stopped inside the JVM: {@link #stuck()} tells the run's owner
 * to abandon the loop's thread once the verdict is {@code grace} old.
 */
final class CallbackWatchdog implements AutoCloseable {

    /** A callback computing this long (CPU time of its thread) is looping: beacons take microseconds. */
    static final Duration CPU_LIMIT = Duration.ofSeconds(10);
    /** A callback waiting this long (wall) is blocked: nothing a plug-in may wait for takes seconds. */
    static final Duration WAIT_LIMIT = Duration.ofSeconds(10);
    /** After a verdict, how long a callback may take to return from its interrupt before its run is abandoned. */
    static final Duration GRACE = Duration.ofSeconds(10);
    private static final long WATCH_MS = 100;

    private final long cpuLimitNanos;
    private final long waitLimitNanos;
    private final long graceNanos;
    private final ThreadMXBean threads = ManagementFactory.getThreadMXBean();
    private final ScheduledExecutorService watcher;

    private volatile Thread thread;
    private volatile String what;
    private volatile long enteredCpuNanos;
    private volatile long waitingSinceNanos;
    private volatile long verdictAtNanos;
    private volatile String verdict;

    CallbackWatchdog() {
        this(CPU_LIMIT, WAIT_LIMIT, GRACE);
    }

    CallbackWatchdog(Duration cpuLimit, Duration waitLimit, Duration grace) {
        this.cpuLimitNanos = cpuLimit.toNanos();
        this.waitLimitNanos = waitLimit.toNanos();
        this.graceNanos = grace.toNanos();
        this.watcher = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "protocol-watchdog");
            t.setDaemon(true);
            return t;
        });
        watcher.scheduleWithFixedDelay(this::watch, WATCH_MS, WATCH_MS, TimeUnit.MILLISECONDS);
    }

    /** A callback begins on this thread; {@code label} names the plug-in, the drone and the callback. */
    void enter(String label) {
        Thread t = Thread.currentThread();
        enteredCpuNanos = cpuNanos(t);
        waitingSinceNanos = 0;
        thread = t;
        what = label;
    }

    void exit() {
        what = null;
        thread = null;
        Thread.interrupted(); // an interrupt meant for that callback must not reach the loop
    }

    /** Why a callback was stopped, or null: the run's results would not be the plug-in's own. */
    String verdict() {
        return verdict;
    }

    /** Whether the stopped callback is still running {@code grace} after its verdict: it will not return. */
    boolean stuck() {
        return verdict != null && what != null && System.nanoTime() - verdictAtNanos > graceNanos;
    }

    private void watch() {
        String label = what;
        Thread t = thread;
        if (label == null || t == null) {
            return;
        }
        long now = System.nanoTime();
        if (verdict != null) {
            return;
        }
        Thread.State state = t.getState();
        boolean waiting = state == Thread.State.WAITING || state == Thread.State.TIMED_WAITING
                || state == Thread.State.BLOCKED;
        if (!waiting) {
            waitingSinceNanos = 0;
        } else if (waitingSinceNanos == 0) {
            waitingSinceNanos = now;
        }
        long cpu = cpuNanos(t) - enteredCpuNanos;
        if (cpu > cpuLimitNanos) {
            stop(t, label + String.format(Locale.ROOT, " ran for %.0f s of CPU time", cpu / 1e9), now);
        } else if (waitingSinceNanos != 0 && now - waitingSinceNanos > waitLimitNanos) {
            stop(t, label + String.format(Locale.ROOT, " waited (%s) for %.0f s", state.name().toLowerCase(Locale.ROOT),
                    (now - waitingSinceNanos) / 1e9), now);
        }
    }

    private void stop(Thread t, String why, long now) {
        verdictAtNanos = now;
        verdict = why;
        t.interrupt();
    }

    private long cpuNanos(Thread t) {
        long cpu = threads.isThreadCpuTimeSupported() ? threads.getThreadCpuTime(t.getId()) : -1;
        // without CPU times (rare JVMs) only waiting can be judged
        return cpu < 0 ? 0 : cpu;
    }

    @Override
    public void close() {
        watcher.shutdownNow();
    }
}
