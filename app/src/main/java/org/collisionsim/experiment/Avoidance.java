package org.collisionsim.experiment;

import java.util.List;
import java.util.Map;
import org.collisionsim.api.DroneStats;
import org.collisionsim.mavlink.Drone;
import org.collisionsim.api.ProtocolView;
import org.collisionsim.report.BeaconStats;

/**
 * The protocol under test, as the experiment sees it: started once every drone has a GPS fix (SPEC §2), stopped
 * at the end, then asked for its per-drone figures.
 */
public interface Avoidance extends AutoCloseable {

    /** The protocol's name ("none" without one). */
    String name();

    /** Whether this protocol is there to prevent collisions: then any collision is its failure (exit 3). */
    boolean avoidsCollisions();

    /** Every parameter, for the results. */
    Map<String, String> describe();

    /** Starts on every drone of the fleet: each node gets its protocol context. */
    void start(Fleet fleet);

    /** The test has begun: drones fly their missions now. */
    void testStarted(long simNanos);

    /**
     * What the protocol reports of a drone from the start of the test to {@code untilNanos}: seconds in each state,
     * its counters ({@link DroneStats#RISKS_SOLVED} among them). Asked once per drone, when the results are built.
     */
    DroneStats stats(int droneId, long untilNanos);

    /** Why the run cannot be trusted any more (a plug-in caught looping or blocked), or null. */
    default String fatal() {
        return null;
    }

    /** Why the protocol stopped on this drone before the end (it threw or blocked), or "". */
    default String failure(int droneId) {
        return "";
    }

    /** Whether the protocol is holding this drone out of its mission now (a stop is then not a stall). */
    boolean isHolding(int droneId);

    boolean emergencyLanded(int droneId);

    BeaconStats beaconStats();

    /** What the protocol shows of a drone now, for the desktop; called on an engine thread. */
    default ProtocolView view(int droneId, long nowNanos) {
        return ProtocolView.NONE;
    }

    /** A drone's protocol state and whom it deals with, nothing to draw: sampled for the results. */
    default ProtocolView status(int droneId, long nowNanos) {
        return ProtocolView.NONE;
    }

    @Override
    void close();
}
