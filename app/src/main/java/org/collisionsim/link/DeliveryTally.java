package org.collisionsim.link;

import java.util.ArrayList;
import java.util.List;

/**
 * Counts, for a run, each possible reception (a frame and one other drone) by the distance between sender and
 * receiver when the frame went on the air, the receptions that happened, and their latency (send to reception):
 * the figures a network study reports. Bins of 50 m up to 1 km, then one for everything farther. Receptions a
 * per-beacon model never judged (the receiver beyond the model's range, where nothing is delivered) are counted
 * apart, without their distance: measuring it would cost every frame a look at every drone.
 */
public final class DeliveryTally {

    private static final double BIN_M = 50;
    private static final int BINS = 21;
    /** Latency histogram: 10 µs buckets up to 100 ms (a 628-byte frame takes 0.9 ms), then one open bucket. */
    private static final long LATENCY_BUCKET_NANOS = 10_000;
    private static final int LATENCY_BUCKETS = 10_000;

    private final long[] attempts = new long[BINS];
    private final long[] delivered = new long[BINS];
    private long beyondRange;
    private long[] latencyBuckets;
    private long latencyCount;
    private double latencySumNanos;
    private long latencyMaxNanos;

    /** One possible reception over {@code distanceM}; returns its bin for {@link #delivered}. */
    public int attempt(double distanceM) {
        int bin = (int) Math.min(BINS - 1, Math.max(0, distanceM) / BIN_M);
        attempts[bin]++;
        return bin;
    }

    /** {@code n} possible receptions beyond the link's range, not judged: none delivered. */
    public void beyondRange(long n) {
        beyondRange += n;
    }

    /** The reception counted in {@code bin} happened {@code latencyNanos} after its frame was sent. */
    public void delivered(int bin, long latencyNanos) {
        delivered[bin]++;
        if (latencyBuckets == null) {
            latencyBuckets = new long[LATENCY_BUCKETS + 1];
        }
        latencyBuckets[(int) Math.min(LATENCY_BUCKETS, Math.max(0, latencyNanos) / LATENCY_BUCKET_NANOS)]++;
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

    public long beyondRange() {
        return beyondRange;
    }

    public Latency latency() {
        if (latencyCount == 0) {
            return Latency.NONE;
        }
        return new Latency(latencySumNanos / latencyCount / 1e6, percentileMs(0.5), percentileMs(0.9),
                percentileMs(0.99), latencyMaxNanos / 1e6);
    }

    /**
     * The upper edge of the bucket holding the {@code q} quantile, capped by the largest latency seen (the open
     * last bucket's edge).
     */
    private double percentileMs(double q) {
        long rank = (long) Math.ceil(q * latencyCount);
        long seen = 0;
        for (int i = 0; i < LATENCY_BUCKETS; i++) {
            seen += latencyBuckets[i];
            if (seen >= rank) {
                return Math.min(latencyMaxNanos, (i + 1) * LATENCY_BUCKET_NANOS) / 1e6;
            }
        }
        return latencyMaxNanos / 1e6;
    }
}
