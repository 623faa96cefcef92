package org.collisionsim.link;

import java.util.List;

/**
 * What the radio did in a run, whatever the link model: each drone's counters (its id as their node), delivery
 * by distance (and the receptions a per-beacon model never judged, beyond its range), the latency of the
 * receptions and the channel's airtime load ({@link AirtimeMeter}). Only a {@code shared} channel (csma, ns3)
 * loses frames to collisions and defers them; a per-beacon model loses every reception by propagation.
 * {@link #NONE} when nothing was sent.
 */
public record ChannelReport(boolean shared, List<ChannelCounters> perDrone, List<DistanceBin> byDistance,
                            long beyondRange, Latency latency, double meanLoad, double peakLoad) {

    public static final ChannelReport NONE =
            new ChannelReport(false, List.of(), List.of(), 0, Latency.NONE, Double.NaN, Double.NaN);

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
