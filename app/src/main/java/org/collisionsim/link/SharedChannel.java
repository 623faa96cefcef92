package org.collisionsim.link;

import java.io.IOException;
import java.util.random.RandomGenerator;

/**
 * A link model that is a whole {@link Channel} (contention, deferral, collisions) rather than a per-beacon verdict:
 * the medium hands it every frame with its send time and gets the receptions back later. The per-beacon methods
 * do not apply; only a medium that drives a channel can use one.
 */
public non-sealed interface SharedChannel extends LinkModel {

    /** A channel of {@code nodes} nodes whose random draws all come from {@code seed}. */
    Channel open(int nodes, long seed) throws IOException;

    /** A channel judges no beacon alone; asking is a medium's bug. */
    @Override
    default boolean delivered(double distanceM, RandomGenerator rng) {
        throw new UnsupportedOperationException("--link " + spec() + " is a shared channel: no per-beacon verdict");
    }

    /** Every drone is a node of the channel, so the medium must not leave any out. */
    @Override
    default double maxRangeM() {
        return Double.POSITIVE_INFINITY;
    }
}
