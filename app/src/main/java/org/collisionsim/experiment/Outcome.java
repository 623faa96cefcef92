package org.collisionsim.experiment;

/** How a run ended, with the process exit code the CLI uses for it. */
public enum Outcome {
    COMPLETED(0), COLLISION(3), ABORTED(4),
    /** Stopped by the user (a signal, the window closed): the conventional 128 + SIGINT. */
    INTERRUPTED(130);

    private final int exitCode;

    /**
     * @param collisionsCount whether a collision is a failure of the run: always with a protocol that avoids
     *                        collisions, and when the run was to stop at one; a run without avoidance that only
     *                        records them (the battery's) completes
     */
    public static Outcome of(boolean interrupted, boolean aborted, boolean collided, boolean collisionsCount) {
        if (interrupted) {
            return INTERRUPTED;
        }
        if (aborted) {
            return ABORTED;
        }
        return collided && collisionsCount ? COLLISION : COMPLETED;
    }

    Outcome(int exitCode) {
        this.exitCode = exitCode;
    }

    public int exitCode() {
        return exitCode;
    }

    public String label() {
        return name().toLowerCase(java.util.Locale.ROOT);
    }
}
