package org.collisionsim.link;

import java.util.ArrayList;
import java.util.List;

/**
 * Counts, for a run, each possible reception (a frame and one other drone) by the distance between sender and
 * receiver when the frame went on the air, the receptions that happened, and their latency (send to reception):
 * the figures a network study reports. Bins of 50 m up to 1 km, then one for everything farther.
 */
public final class DeliveryTally {

    private static final double BIN_M = 50;
    private static final int BINS = 21;

    private final long[] attempts = new long[BINS];
    private final long[] delivered = new long[BINS];
    private long latencyCount;
    private double latencySumNanos;
    private long latencyMaxNanos;

    /** One possible reception over {@code distanceM}; returns its bin for {@link #delivered}. */
    public int attempt(double distanceM) {
        int bin = (int) Math.min(BINS - 1, Math.max(0, distanceM) / BIN_M);
        attempts[bin]++;
        return bin;
    }

    /** The reception counted in {@code bin} happened {@code latencyNanos} after its frame was sent. */
    public void delivered(int bin, long latencyNanos) {
        delivered[bin]++;
        latencyCount++;
        latencySumNanos += latencyNanos;
        latencyMaxNanos = Math.max(latencyMaxNanos, latencyNanos);
    }

    /** The bins with at least one attempt, nearest first. */
    public List<DistanceBin> bins() {
        List<DistanceBin> out = new ArrayList<>();
        for (int i = 0; i < BINS; i++) {
            if (attempts[i] > 0) {
                out.add(new DistanceBin(i * BIN_M, i == BINS - 1 ? Double.POSITIVE_INFINITY : (i + 1) * BIN_M,
                        attempts[i], delivered[i]));
            }
        }
        return out;
    }

    public double meanLatencyMs() {
        return latencyCount == 0 ? Double.NaN : latencySumNanos / latencyCount / 1e6;
    }

    public double maxLatencyMs() {
        return latencyCount == 0 ? Double.NaN : latencyMaxNanos / 1e6;
    }
}
