package org.collisionsim.protocol.mbcap;

import java.util.ArrayDeque;

/**
 * The highest speed a drone flew within the last window, for its risk distance: a drone that has just stopped for
 * a risk still judges that risk at the speed it was flying, so the risk does not vanish (and the drone resume)
 * merely because it stands still. One per drone, called from its protocol's thread only.
 */
final class RecentSpeed {

    private record Sample(long atNanos, double speedMps) {
    }

    private final long windowNanos;
    private final ArrayDeque<Sample> samples = new ArrayDeque<>();

    RecentSpeed(long windowNanos) {
        this.windowNanos = windowNanos;
    }

    /** Records the speed now and returns the highest of the window. */
    double update(long nowNanos, double speedMps) {
        // Samples kept in decreasing speed: one slower than a newer one can never be the maximum again.
        while (!samples.isEmpty() && samples.peekLast().speedMps() <= speedMps) {
            samples.pollLast();
        }
        samples.addLast(new Sample(nowNanos, speedMps));
        while (samples.peekFirst().atNanos() < nowNanos - windowNanos) {
            samples.pollFirst();
        }
        return samples.peekFirst().speedMps();
    }
}
