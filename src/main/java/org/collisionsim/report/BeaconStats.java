package org.collisionsim.report;

import java.util.List;
import org.collisionsim.link.ChannelCounters;

/**
 * Beacon counts of a run with the avoidance protocol (all zero without it); {@code foreign} counts the datagrams
 * the Broker ignored because they came from no Beaconing of the run. With a shared-channel link ({@code csma},
 * {@code ns3}) {@code channel} holds each drone's counters, its {@code node} being the drone id; else it is empty.
 */
public record BeaconStats(long sent, long delivered, long lostByModel, long malformed, long foreign,
                          List<ChannelCounters> channel) {

    public static final BeaconStats NONE = new BeaconStats(0, 0, 0, 0, 0, List.of());

    public BeaconStats {
        channel = List.copyOf(channel);
    }

    /** Receptions lost because frames overlapped at the receiver (shared channels only). */
    public long lostByCollision() {
        return channel.stream().mapToLong(ChannelCounters::lostByCollision).sum();
    }

    /** Frames held back by a busy channel or a running backoff (shared channels only). */
    public long deferred() {
        return channel.stream().mapToLong(ChannelCounters::deferred).sum();
    }
}
