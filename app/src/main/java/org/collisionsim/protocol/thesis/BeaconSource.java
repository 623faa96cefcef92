package org.collisionsim.protocol.thesis;

import org.collisionsim.api.UtmPoint;

import java.util.List;
import java.util.Optional;

/**
 * What a drone's beacon is made of, read at every beacon: its own fix from telemetry, its mission progress and
 * its protocol state (from its CollisionDetector). Implementations return current values and must be safe to
 * call from the beaconing thread.
 */
public interface BeaconSource {

    /** The latest position fix; beaconing starts only once there is one. */
    OwnFix fix();

    /** The detector's state and the drone it avoids (−1 for none), read together. */
    Status status();

    /** Risks solved so far. */
    int eventCount();

    /** The mission waypoints not yet passed, the next one first. */
    List<UtmPoint> remainingWaypoints();

    /** Where the drone is moving aside to, while it is {@link ProtocolState#MOVING_ASIDE}. */
    Optional<UtmPoint> safePoint();

    /** A state and the drone being avoided in it (−1 for none), from one moment. */
    record Status(ProtocolState state, int avoidingId) {
    }
}
