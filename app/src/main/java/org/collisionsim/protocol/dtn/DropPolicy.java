package org.collisionsim.protocol.dtn;

import java.util.Locale;

/**
 * What a full buffer gives up for a message that arrives (or that the drone makes), after the queueing policies of
 * Lindgren and Phanse, "Evaluation of queueing policies and forwarding strategies for routing in intermittently
 * connected networks" (COMSWARE 2006), who found dropping the oldest message the best of the simple ones.
 */
enum DropPolicy {
    /** Drop the message made longest ago (the least lifetime left when all share one TTL): their "drop oldest". */
    OLDEST,
    /** Drop the message this drone has held longest, whenever it was made: their FIFO "drop front". */
    FIFO,
    /** Keep what is held and refuse the newcomer ("drop tail"), as a plain bounded queue does. */
    TAIL;

    /** The parameter's value: {@code oldest}, {@code fifo}, {@code tail}. */
    String key() {
        return name().toLowerCase(Locale.ROOT);
    }

    static DropPolicy of(String key) {
        return valueOf(key.toUpperCase(Locale.ROOT));
    }
}
