package org.collisionsim.clock;

import java.time.Duration;
import java.util.concurrent.TimeUnit;

/** Real time scaled by a speed-up factor, from {@link System#nanoTime()}. */
public final class ScaledClock implements SimClock {

    private final double speedup;
    private final long wallEpochNanos;

    public ScaledClock(double speedup) {
        if (!(speedup > 0) || Double.isInfinite(speedup)) {
            throw new IllegalArgumentException("speedup must be a positive number, got " + speedup);
        }
        this.speedup = speedup;
        this.wallEpochNanos = System.nanoTime();
    }

    @Override
    public long nanos() {
        return (long) ((System.nanoTime() - wallEpochNanos) * speedup);
    }

    @Override
    public double speedup() {
        return speedup;
    }

    @Override
    public void sleep(Duration simDuration) throws InterruptedException {
        TimeUnit.NANOSECONDS.sleep(wallNanos(simDuration));
    }
}
