package org.collisionsim.link;

import java.util.List;

/**
 * What a shared channel did in a run: each drone's counters (its id as their node), delivery by distance, and the
 * latency of the receptions. {@link #NONE} for a per-beacon link model.
 */
public record ChannelReport(List<ChannelCounters> perDrone, List<DistanceBin> byDistance, double meanLatencyMs,
                            double maxLatencyMs) {

    public static final ChannelReport NONE = new ChannelReport(List.of(), List.of(), Double.NaN, Double.NaN);

    public ChannelReport {
        perDrone = List.copyOf(perDrone);
        byDistance = List.copyOf(byDistance);
    }

    public boolean isEmpty() {
        return perDrone.isEmpty();
    }

    /** Receptions lost because frames overlapped at the receiver. */
    public long lostByCollision() {
        return perDrone.stream().mapToLong(ChannelCounters::lostByCollision).sum();
    }

    /** Frames held back by a busy channel or a running backoff. */
    public long deferred() {
        return perDrone.stream().mapToLong(ChannelCounters::deferred).sum();
    }
}
