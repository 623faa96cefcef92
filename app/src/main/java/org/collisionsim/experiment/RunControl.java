package org.collisionsim.experiment;

import java.util.Optional;

/**
 * Who decides when a run moves on, and who can end it: the command line lets it proceed by itself; the desktop's
 * Take off and Start test buttons grant the two steps one at a time (SPEC §3), and closing the window (or a signal)
 * stops it. Thread-safe: granted from any thread, read by the experiment thread.
 */
public final class RunControl {

    private volatile boolean automatic;
    private volatile boolean takeOffGranted;
    private volatile boolean testGranted;
    private volatile String stopReason;

    private RunControl(boolean automatic) {
        this.automatic = automatic;
    }

    /** Takes off and starts the test as soon as the drones are ready. */
    public static RunControl automatic() {
        return new RunControl(true);
    }

    /** Waits at "ready to fly" and at "ready to begin test" until {@link #takeOff()} and {@link #startTest()}. */
    public static RunControl manual() {
        return new RunControl(false);
    }

    /**
     * Switches between proceeding by itself and waiting for the two grants (the desktop's "automatic" tick): on, the
     * run leaves each waiting phase at the instant it is ready, as on the command line.
     */
    public void automatic(boolean on) {
        automatic = on;
    }

    public void takeOff() {
        takeOffGranted = true;
    }

    public void startTest() {
        testGranted = true;
    }

    /** Ends the run: every drone lands, the vehicles stop, the results so far are written as "interrupted". */
    public void stop(String reason) {
        if (stopReason == null) {
            stopReason = reason;
        }
    }

    /** Whether the run may leave {@code phase}: only the two waiting phases ask. */
    boolean mayLeave(Phase phase) {
        return automatic || switch (phase) {
            case READY_TO_FLY -> takeOffGranted;
            case READY_TO_BEGIN -> testGranted;
            default -> true;
        };
    }

    Optional<String> stopRequested() {
        return Optional.ofNullable(stopReason);
    }
}
