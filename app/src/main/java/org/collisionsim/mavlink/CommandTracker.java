package org.collisionsim.mavlink;

import java.time.Duration;
import java.util.ArrayDeque;
import java.util.Deque;
import org.collisionsim.clock.SimClock;

/**
 * A drone's order queue and its state machine (SPEC §5): requested (queued) → sent → waiting for the answer →
 * ok | error. One order is in flight at a time; the next one is sent when the drone's next packet arrives.
 * An unanswered step is sent again after {@code timeout} of simulated time, at most {@code retries} times;
 * progress in the exchange renews the budget. Pure logic on the injected clock; owned by one thread.
 */
final class CommandTracker {

    private final SimClock clock;
    private final long timeoutNanos;
    private final int retries;
    private final Deque<Order<?>> queue = new ArrayDeque<>();
    private Order<?> inFlight;
    private long deadlineNanos;
    private int retriesLeft;
    private boolean freeResend;
    /** Orders (or steps of one) sent again because no answer came in time: what a lossy link costs. */
    private long resends;

    /**
     * The shortest wait for an answer in wall time. A reply's delay is wall time (scheduling, a busy CPU), so at a
     * high speed-up a purely simulated timeout would re-send orders whose answers are merely on their way.
     */
    static final Duration MIN_WALL_TIMEOUT = Duration.ofMillis(400);

    CommandTracker(SimClock clock, Duration timeout, int retries) {
        this.clock = clock;
        this.timeoutNanos = Math.max(timeout.toNanos(), (long) (MIN_WALL_TIMEOUT.toNanos() * clock.speedup()));
        this.retries = retries;
    }

    void submit(Order<?> order) {
        queue.addLast(order);
    }

    /** A packet from the drone: it may answer the order in flight; then the next queued order goes out. */
    void onPacket(Object payload, DroneLink link) {
        if (inFlight != null) {
            react(inFlight.onMessage(payload, link));
        }
        checkTimeout(link);
        while (inFlight == null && !queue.isEmpty()) {
            start(queue.pollFirst(), link);
        }
    }

    /** Periodic check of the in-flight order's timeout, also while the drone is silent. */
    void tick(DroneLink link) {
        checkTimeout(link);
    }

    /** Fails every queued order, not the one in flight (which has gone out already). */
    void failQueued(CommandResult result) {
        while (!queue.isEmpty()) {
            fail(queue.pollFirst(), result);
        }
    }

    /** Fails the order in flight and every queued one (link lost, controller closed). */
    void failAll(CommandResult result) {
        if (inFlight != null) {
            fail(inFlight, result);
            inFlight = null;
        }
        while (!queue.isEmpty()) {
            fail(queue.pollFirst(), result);
        }
    }

    long resends() {
        return resends;
    }

    boolean idle() {
        return inFlight == null && queue.isEmpty();
    }

    /** The order in flight, or null. */
    Order<?> inFlight() {
        return inFlight;
    }

    private void start(Order<?> order, DroneLink link) {
        inFlight = order;
        retriesLeft = retries;
        freeResend = false;
        deadlineNanos = clock.nanos() + timeoutNanos;
        order.send(link);
        if (order.future.isDone()) {
            inFlight = null;
        }
    }

    private void react(Order.Reaction reaction) {
        switch (reaction) {
            case IGNORED -> { }
            case PROGRESS -> {
                retriesLeft = retries;
                deadlineNanos = clock.nanos() + timeoutNanos;
            }
            case RESEND_LATER -> {
                freeResend = true;
                deadlineNanos = clock.nanos() + timeoutNanos;
            }
            case DONE -> inFlight = null;
        }
        if (inFlight != null && inFlight.future.isDone()) {
            inFlight = null;
        }
    }

    private void checkTimeout(DroneLink link) {
        if (inFlight == null || clock.nanos() < deadlineNanos) {
            return;
        }
        if (freeResend) {
            freeResend = false;
        } else if (retriesLeft > 0) {
            retriesLeft--;
        } else {
            fail(inFlight, CommandResult.TIMEOUT);
            inFlight = null;
            return;
        }
        deadlineNanos = clock.nanos() + timeoutNanos;
        resends++;
        inFlight.retransmit(link);
        if (inFlight.future.isDone()) {
            inFlight = null;
        }
    }

    private static <T> void fail(Order<T> order, CommandResult result) {
        order.future.complete(order.failure(result));
    }
}
