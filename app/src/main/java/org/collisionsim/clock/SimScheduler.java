package org.collisionsim.clock;

import java.time.Duration;
import java.util.concurrent.ScheduledFuture;

/**
 * Work on simulated time (beacons, risk checks, collision checks, physics ticks, command timeouts), and the way a
 * run's driver thread lets time pass: the run's {@link EventLoop}, on virtual time or paced to the wall clock. The
 * pure logic sees only this interface.
 */
public interface SimScheduler extends AutoCloseable {

    SimClock clock();

    default ScheduledFuture<?> every(Duration simPeriod, Runnable task) {
        return every(Duration.ZERO, simPeriod, task);
    }

    ScheduledFuture<?> every(Duration simInitialDelay, Duration simPeriod, Runnable task);

    ScheduledFuture<?> after(Duration simDelay, Runnable task);

    /** Runs the task as soon as possible (virtual time: at the current instant, after what is already due). */
    void execute(Runnable task);

    /**
     * Called by the run's driver while it waits for something to happen: runs the next instant's events (paced: no
     * earlier than their wall deadline).
     */
    void idle();

    @Override
    void close();
}
