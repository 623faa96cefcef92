package org.collisionsim.api;

/** A timer of {@link DroneContext#every} or {@link DroneContext#after}. */
public interface Timer {

    /** No more runs after this one; harmless when already cancelled or done. */
    void cancel();
}
