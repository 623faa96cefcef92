package org.collisionsim.report;

import org.collisionsim.link.ChannelReport;

/**
 * Beacon counts of a run with the avoidance protocol (all zero without it); {@code foreign} is kept for the
 * results' format and is always 0: the medium is in memory, so no datagram comes from outside the run. With a
 * shared-channel link ({@code csma}, {@code ns3}) {@code channel} says what the channel did; else it is
 * {@link ChannelReport#NONE}.
 */
public record BeaconStats(long sent, long delivered, long lostByModel, long malformed, long foreign,
                          ChannelReport channel) {

    public static final BeaconStats NONE = new BeaconStats(0, 0, 0, 0, 0, ChannelReport.NONE);
}
