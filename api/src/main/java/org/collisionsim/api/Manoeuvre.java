package org.collisionsim.api;

import java.util.concurrent.CompletionStage;

/**
 * An order that takes the drone somewhere: first whether the flight controller took it, then whether the drone got
 * there. ArduCopter reports no arrival for a guided go-to or an altitude change; the engine judges it from the
 * drone's telemetry (see each order). Both stages complete as callbacks on the run's event loop, like every order's
 * outcome: in the one of {@link #arrived()}, {@link DroneContext#nowNanos()} is the instant of arrival.
 *
 * @since 1.1.0
 */
public interface Manoeuvre {

    /** DONE when the flight controller took the order; REFUSED or TIMED_OUT as for any order. */
    CompletionStage<OrderOutcome> accepted();

    /**
     * DONE once the drone is there; REFUSED when the order was not accepted, or when another order (the protocol's
     * or the engine's: a landing, the end of the test) took the drone elsewhere first, the detail saying which;
     * TIMED_OUT when it is not there within the order's bound.
     */
    CompletionStage<OrderOutcome> arrived();

    /** The manoeuvre of these two stages (for an engine, or a test's fake drone). */
    static Manoeuvre of(CompletionStage<OrderOutcome> accepted, CompletionStage<OrderOutcome> arrived) {
        return new Manoeuvre() {
            @Override
            public CompletionStage<OrderOutcome> accepted() {
                return accepted;
            }

            @Override
            public CompletionStage<OrderOutcome> arrived() {
                return arrived;
            }
        };
    }
}
