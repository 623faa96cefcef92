package org.collisionsim.protocol.thesis;

import java.util.Map;
import org.collisionsim.api.UtmPoint;

/**
 * What the collision detector needs at each step.
 *
 * @param position   own latest position (UTM, relative altitude)
 * @param speedMps   own horizontal speed
 * @param own        own last beacon sent, or null before the first one
 * @param resumePath own beacon as it would be if the drone resumed its mission now: predicted positions from here
 *                   along the waypoints not yet passed at its cruise speed, fix now; null when not known (the
 *                   detector then checks {@code own} instead). Checked before every resume (docs/protocol.md)
 * @param neighbours newest unexpired beacon of each other drone, by drone id (the protocol's own inbox drops a
 *                   beacon older than t1 from its arrival, so a missing id means "gone")
 */
public record DetectorInput(UtmPoint position, double speedMps, TimedBeacon own, TimedBeacon resumePath,
                            Map<Integer, TimedBeacon> neighbours) {

    public DetectorInput {
        if (position == null) {
            throw new IllegalArgumentException("position is null");
        }
        neighbours = Map.copyOf(neighbours);
    }
}
