package org.collisionsim.report;

/**
 * Beacon counts of a run with the avoidance protocol (all zero without it); {@code foreign} is kept for the
 * results' format and is always 0: the medium is in memory, so no datagram comes from outside the run.
 */
public record BeaconStats(long sent, long delivered, long lostByModel, long malformed, long foreign) {

    public static final BeaconStats NONE = new BeaconStats(0, 0, 0, 0, 0);
}
