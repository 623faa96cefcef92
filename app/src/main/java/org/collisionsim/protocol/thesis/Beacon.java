package org.collisionsim.protocol.thesis;

import java.util.List;

/**
 * One beacon (SPEC §8, thesis figure 22).
 *
 * @param droneId      sender
 * @param eventCount   risks solved so far by the sender
 * @param sequence     sender's beacon counter
 * @param state        sender's protocol state
 * @param avoidingId   the drone the sender is avoiding, or -1
 * @param speedMps     sender's horizontal speed
 * @param ageNanos     Δt: nanoseconds from the position fix the points were computed from to this send
 * @param points       UTM x (easting), y (northing), z (relative altitude) of the sender's current and future
 *                     positions; the first is where it was at the fix
 */
public record Beacon(short droneId, short eventCount, int sequence, ProtocolState state, short avoidingId,
                     float speedMps, long ageNanos, List<BeaconPoint> points) {

    public static final int MAX_POINTS = 120;

    public Beacon {
        points = List.copyOf(points);
        if (points.size() > MAX_POINTS) {
            throw new IllegalArgumentException("a beacon holds at most " + MAX_POINTS + " points, got " + points.size());
        }
    }

    /** A point carried in a beacon: UTM metres as 32-bit floats, as on the wire. */
    public record BeaconPoint(float x, float y, float z) {
    }
}
