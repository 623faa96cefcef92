package org.collisionsim.mavlink;

import java.util.concurrent.CompletableFuture;

/**
 * One request to a drone and its exchange: {@link #send} transmits the current step, {@link #onMessage} reads the
 * drone's answers. The {@link CommandTracker} owns timing (timeouts, re-sends) and completion by failure.
 *
 * @param <T> what the order yields
 */
abstract class Order<T> {

    /** How a message moved an order on. */
    enum Reaction {
        /** Not an answer to this order. */
        IGNORED,
        /** The exchange advanced: the timeout and the retry budget start again. */
        PROGRESS,
        /** The order completed its future. */
        DONE,
        /** A temporary refusal: send again after one timeout, without spending a retry. */
        RESEND_LATER
    }

    final CompletableFuture<T> future = new CompletableFuture<>();

    abstract String name();

    /** Transmits (or re-transmits) the current step. May complete the future (orders without an answer). */
    abstract void send(DroneLink link);

    abstract Reaction onMessage(Object payload, DroneLink link);

    /** The value this order yields when it fails for a reason outside the exchange (timeout, link lost). */
    abstract T failure(CommandResult result);

    /** Called when a timeout spends a retry; by default the same step is sent again. */
    void retransmit(DroneLink link) {
        send(link);
    }

    final Reaction done(T value) {
        future.complete(value);
        return Reaction.DONE;
    }

    @Override
    public String toString() {
        return name();
    }
}
