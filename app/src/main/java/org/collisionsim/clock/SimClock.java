package org.collisionsim.clock;

import java.time.Duration;

/**
 * The simulation clock every timer and timeout reads. Simulated time runs {@link #speedup()} times faster
 * than wall time; reported times are simulated seconds.
 */
public interface SimClock {

    /** Simulated nanoseconds since this clock's epoch (the start of the run). */
    long nanos();

    /** How many simulated seconds pass per wall second. */
    double speedup();

    default double seconds() {
        return nanos() / 1e9;
    }

    /** Wall-clock nanoseconds that correspond to the given simulated duration. */
    default long wallNanos(long simNanos) {
        return Math.max(1, (long) (simNanos / speedup()));
    }

    default long wallNanos(Duration simDuration) {
        return wallNanos(simDuration.toNanos());
    }

    /**
     * Blocks the calling thread until the given simulated duration has passed. Only for drivers (threads
     * around the pure logic), never for the logic itself.
     */
    void sleep(Duration simDuration) throws InterruptedException;
}
