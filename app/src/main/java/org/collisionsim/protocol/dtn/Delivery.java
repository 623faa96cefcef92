package org.collisionsim.protocol.dtn;

/** A message's first arrival at its destination, as the destination's deliveries.csv lists it. */
record Delivery(MessageId id, int destination, long createdNanos, long deliveredNanos, int hops, int bodyBytes,
                int fromId) {

    double latencyS() {
        return (deliveredNanos - createdNanos) / 1e9;
    }
}
