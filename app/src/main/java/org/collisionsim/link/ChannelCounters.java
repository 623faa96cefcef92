package org.collisionsim.link;

/**
 * What one node of a {@link Channel} saw. Losses are counted at the receiver: a frame from a neighbour that did
 * not arrive is lost by propagation (too weak, or the loss draw) or by collision (another frame overlapped it at
 * this receiver, or this node was itself transmitting).
 *
 * @param node     its index in the channel; in a run's results, the drone id
 * @param sent     frames it put on the air
 * @param deferred frames it had to hold back because the channel was busy or a backoff was running
 */
public record ChannelCounters(int node, long sent, long received, long lostByPropagation, long lostByCollision,
                              long deferred) {
}
