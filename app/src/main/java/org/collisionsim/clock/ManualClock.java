package org.collisionsim.clock;

import java.time.Duration;

/**
 * A clock that moves only when told to: pure logic is tested on it without threads or sleeps.
 * {@link #sleep} advances the clock instead of waiting.
 */
public final class ManualClock implements SimClock {

    private volatile long nanos;

    public ManualClock() {
        this(0);
    }

    public ManualClock(long startNanos) {
        this.nanos = startNanos;
    }

    @Override
    public long nanos() {
        return nanos;
    }

    @Override
    public double speedup() {
        return 1.0;
    }

    public synchronized void advance(Duration d) {
        nanos += d.toNanos();
    }

    public synchronized void advanceMillis(long ms) {
        nanos += ms * 1_000_000L;
    }

    public synchronized void set(long newNanos) {
        nanos = newNanos;
    }

    @Override
    public void sleep(Duration simDuration) {
        advance(simDuration);
    }
}
