package org.collisionsim.report;

/** Beacon counts of a run with the avoidance protocol (all zero without it). */
public record BeaconStats(long sent, long delivered, long lostByModel, long malformed) {

    public static final BeaconStats NONE = new BeaconStats(0, 0, 0, 0);
}
