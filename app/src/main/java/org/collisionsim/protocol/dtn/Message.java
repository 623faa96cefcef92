package org.collisionsim.protocol.dtn;

/**
 * One message as it travels: its id, its destination, when it was made and how long it may live (the simulation
 * clock is the run's, the same for every drone, so the creation time is absolute, as a bundle's creation timestamp
 * and lifetime are in RFC 9171 §4.2.2), the size of its body and the hops it has made so far (0 at its source).
 */
record Message(MessageId id, int destination, long createdNanos, long lifetimeNanos, int bodyBytes, int hops) {

    /** When it expires: no drone keeps, sends or takes it from then on. */
    long expiresNanos() {
        return createdNanos + lifetimeNanos;
    }

    boolean expired(long nowNanos) {
        return nowNanos >= expiresNanos();
    }

    /** The copy a drone takes from another: one hop more. */
    Message hopped() {
        return new Message(id, destination, createdNanos, lifetimeNanos, bodyBytes, Math.min(255, hops + 1));
    }
}
