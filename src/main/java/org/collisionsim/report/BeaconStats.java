package org.collisionsim.report;

import org.collisionsim.link.ChannelReport;

/**
 * Beacon counts of a run with the avoidance protocol (all zero without it); {@code foreign} counts the datagrams
 * the Broker ignored because they came from no Beaconing of the run. With a shared-channel link ({@code csma},
 * {@code ns3}) {@code channel} says what the channel did; else it is {@link ChannelReport#NONE}.
 */
public record BeaconStats(long sent, long delivered, long lostByModel, long malformed, long foreign,
                          ChannelReport channel) {

    public static final BeaconStats NONE = new BeaconStats(0, 0, 0, 0, 0, ChannelReport.NONE);
}
