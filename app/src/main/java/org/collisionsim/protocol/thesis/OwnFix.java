package org.collisionsim.protocol.thesis;

import org.collisionsim.api.UtmPoint;

/**
 * A drone's own latest position fix from its flight controller.
 *
 * @param fixNanos  simulated time the fix was received
 * @param position  where the drone was (UTM, relative altitude)
 * @param speedMps  horizontal speed
 */
public record OwnFix(long fixNanos, UtmPoint position, double speedMps) {
}
