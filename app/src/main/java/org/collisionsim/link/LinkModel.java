package org.collisionsim.link;

import java.util.Map;
import java.util.random.RandomGenerator;

/**
 * The wireless link between two drones (SPEC §7), applied by the radio medium per sender → receiver. Randomness
 * comes from the caller's generator, so a run with a fixed seed repeats.
 */
public sealed interface LinkModel permits Unrestricted, FixedRange, Wifi80211a, SharedChannel {

    /** Whether one beacon sent over {@code distanceM} metres arrives. */
    boolean delivered(double distanceM, RandomGenerator rng);

    /**
     * A distance from which on nothing is ever delivered (infinite if none): the medium need not look at
     * receivers farther away.
     */
    double maxRangeM();

    /**
     * The 802.11a rate its frames go at, Mbit/s, for their airtime: broadcast frames go at the basic rate, as no
     * acknowledgement tells the sender a faster one works.
     */
    default int rateMbps() {
        return 6;
    }

    /** The CLI form, as {@link LinkModels#parse} reads it. */
    String spec();

    /** Settings the spec does not spell out (an {@code ns3:FILE}'s), for a run's record of its configuration. */
    default Map<String, String> settings() {
        return Map.of();
    }
}
