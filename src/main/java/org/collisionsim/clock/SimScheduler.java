package org.collisionsim.clock;

import java.time.Duration;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.ThreadFactory;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * Periodic work (beacons, risk checks, collision checks) on simulated periods: a period of P simulated
 * milliseconds runs every P / speedup wall milliseconds. A task that throws is logged and keeps its
 * schedule, so one failing drone does not stop the others.
 */
public final class SimScheduler implements AutoCloseable {

    private final SimClock clock;
    private final ScheduledExecutorService executor;

    public SimScheduler(SimClock clock, String threadName, int threads) {
        this.clock = clock;
        AtomicInteger counter = new AtomicInteger();
        ThreadFactory factory = r -> {
            Thread t = new Thread(r, threads == 1 ? threadName : threadName + "-" + counter.incrementAndGet());
            t.setDaemon(true);
            return t;
        };
        this.executor = Executors.newScheduledThreadPool(threads, factory);
    }

    public SimClock clock() {
        return clock;
    }

    public ScheduledFuture<?> every(Duration simPeriod, Runnable task) {
        return every(Duration.ZERO, simPeriod, task);
    }

    public ScheduledFuture<?> every(Duration simInitialDelay, Duration simPeriod, Runnable task) {
        long periodWall = clock.wallNanos(simPeriod);
        long delayWall = simInitialDelay.isZero() ? 0 : clock.wallNanos(simInitialDelay);
        return executor.scheduleAtFixedRate(guarded(task), delayWall, periodWall, TimeUnit.NANOSECONDS);
    }

    public ScheduledFuture<?> after(Duration simDelay, Runnable task) {
        return executor.schedule(guarded(task), clock.wallNanos(simDelay), TimeUnit.NANOSECONDS);
    }

    public void execute(Runnable task) {
        executor.execute(guarded(task));
    }

    private static Runnable guarded(Runnable task) {
        return () -> {
            try {
                task.run();
            } catch (RuntimeException e) {
                System.err.println("warning: periodic task failed: " + e);
            }
        };
    }

    @Override
    public void close() {
        executor.shutdownNow();
        try {
            executor.awaitTermination(2, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
