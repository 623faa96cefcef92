package org.collisionsim.api;

/**
 * How an order to the drone ended.
 *
 * @param status what happened
 * @param detail the flight controller's reason, for the log ("" when done)
 */
public record OrderOutcome(Status status, String detail) {

    public enum Status {
        /** The flight controller accepted it. */
        DONE,
        /** The flight controller refused it, or it failed. */
        REFUSED,
        /** No answer in time (after the engine's retries), or the drone's link was lost. */
        TIMED_OUT
    }

    public static final OrderOutcome DONE = new OrderOutcome(Status.DONE, "");

    public boolean done() {
        return status == Status.DONE;
    }

    @Override
    public String toString() {
        return detail.isEmpty() ? status.name() : status + " (" + detail + ")";
    }
}
