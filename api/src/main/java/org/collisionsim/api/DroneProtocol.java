package org.collisionsim.api;

import java.util.List;

/**
 * The protocol on one drone. The engine calls every method inline on the run's event loop thread, one call at a
 * time for all drones (timers and order outcomes included), so an instance needs no locks of its own. A method
 * that throws is reported once for that drone and ends the protocol on it only: the engine puts the drone back on
 * its mission if the protocol had taken it out (or lands it, if it cannot), its figures so far are kept, and the
 * run (outcome {@code completed-with-failure}) and the other drones go on. One that loops or blocks stops the whole
 * run, so the engine's watchdog
 * voids the run after 10 s of CPU time or 10 s of waiting. Never block: wait for an order with
 * {@code thenAccept}, not {@code join}.
 */
public interface DroneProtocol {

    /** Every drone has a GPS fix, before set-up and take-off: a protocol may start talking now. */
    default void start() {
    }

    /** The test has begun: drones fly their missions now; orders are meant for this phase. */
    default void testStarted() {
    }

    /** The test has ended (or the run was aborted): the last callback; timers and the radio stop after it. */
    default void testFinished() {
    }

    /**
     * Its drone landed and disarmed during the test (at the end of its mission, or after a landing the protocol or
     * the engine ordered): a good moment to stop its timers, since nothing of the drone's flight is left. The
     * radio still works until the test ends. @since 1.1.0
     */
    default void landed() {
    }

    /** Whether it holds its drone out of its mission now: a drone standing still is then no stall. */
    default boolean holding() {
        return false;
    }

    /** Whether it landed its drone before the end of its mission on purpose (that is then no abort). */
    default boolean emergencyLanded() {
        return false;
    }

    /** What the desktop shows of the drone now: its state, the drone it deals with, what to draw. */
    default ProtocolView view(long nowNanos) {
        return ProtocolView.NONE;
    }

    /**
     * Its state and the drone it deals with now, nothing to draw: what the engine samples five times a second
     * for the results (protocol-states.csv, the waits), watched or not. By default {@link #view}'s without its
     * overlays; a protocol whose overlays are costly to build (a band per neighbour's beacon) answers this alone.
     *
     * @since 1.2.0
     */
    default ProtocolView status(long nowNanos) {
        ProtocolView v = view(nowNanos);
        return v == null || v.overlays().isEmpty() ? v : new ProtocolView(v.state(), v.avoidingId(), List.of());
    }

    /**
     * Its figures for the results, from the start of the test to {@code untilNanos} (the drone's landing, or the
     * end of the run): asked once, after {@link #testFinished()}.
     */
    DroneStats stats(long untilNanos);
}
