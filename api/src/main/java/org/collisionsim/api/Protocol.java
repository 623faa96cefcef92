package org.collisionsim.api;

import java.util.Map;

/** A protocol configured for one run: the same for every drone, so it must hold no per-drone state. */
public interface Protocol {

    /** The factory's name. */
    String name();

    /** The effective value of every parameter by key, recorded in the results as {@code protocol.<key>}. */
    Map<String, String> parameters();

    /** Whether it is there to prevent collisions: then any collision is its failure (exit 3). */
    default boolean avoidsCollisions() {
        return true;
    }

    /**
     * Whether it talks over the {@link Radio}; a protocol that does not gets no radio on the medium.
     */
    default boolean usesRadio() {
        return true;
    }

    /**
     * The protocol on one drone, made once every drone has a GPS fix. Called inline on the run's event loop
     * thread, like every later callback of the instance.
     */
    DroneProtocol create(DroneContext drone);
}
