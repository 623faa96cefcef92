package org.collisionsim.experiment;

import java.util.Locale;

/** How a run ended, with the process exit code the CLI uses for it. */
public enum Outcome {
    COMPLETED(0), COLLISION(3), ABORTED(4),
    /**
     * Every drone flew to its landing, but the protocol failed (threw) on at least one of them: the run's figures
     * are not the protocol's own, so a script must not take it for a clean pass.
     */
    COMPLETED_WITH_FAILURE(5),
    /** Stopped by the user (a signal, the window closed): the conventional 128 + SIGINT. */
    INTERRUPTED(130);

    private final int exitCode;

    /**
     * @param collisionsCount whether a collision is a failure of the run: always with a protocol that avoids
     *                        collisions, and when the run was to stop at one; a run without avoidance that only
     *                        records them (the battery's) completes
     * @param protocolFailed  whether the protocol failed on a drone (its drone went on without it)
     */
    public static Outcome of(boolean interrupted, boolean aborted, boolean collided, boolean collisionsCount,
                             boolean protocolFailed) {
        if (interrupted) {
            return INTERRUPTED;
        }
        if (aborted) {
            return ABORTED;
        }
        if (collided && collisionsCount) {
            return COLLISION;
        }
        return protocolFailed ? COMPLETED_WITH_FAILURE : COMPLETED;
    }

    Outcome(int exitCode) {
        this.exitCode = exitCode;
    }

    public int exitCode() {
        return exitCode;
    }

    /** As results and the command line name it: "completed", "completed-with-failure", ... */
    public String label() {
        return name().toLowerCase(Locale.ROOT).replace('_', '-');
    }
}
