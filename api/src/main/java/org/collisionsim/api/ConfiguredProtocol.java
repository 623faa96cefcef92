package org.collisionsim.api;

import java.util.Map;
import java.util.function.Function;

/**
 * A {@link Protocol} made of its parts, for a factory's {@code configure} that needs no class of its own.
 *
 * @param name             the factory's name
 * @param parameters       the effective value of every parameter by key
 * @param avoidsCollisions whether a collision is this protocol's failure
 * @param creator          makes the protocol on one drone
 */
public record ConfiguredProtocol(String name, Map<String, String> parameters, boolean avoidsCollisions,
                                 Function<DroneContext, DroneProtocol> creator) implements Protocol {

    public ConfiguredProtocol {
        parameters = Map.copyOf(parameters);
    }

    @Override
    public DroneProtocol create(DroneContext drone) {
        return creator.apply(drone);
    }
}
