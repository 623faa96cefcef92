package org.collisionsim.protocol.dtn;

import java.nio.file.Path;
import java.util.List;
import org.collisionsim.api.ConfiguredProtocol;
import org.collisionsim.api.InputException;
import org.collisionsim.api.Parameter;
import org.collisionsim.api.ParameterValues;
import org.collisionsim.api.Parameters;
import org.collisionsim.api.Protocol;
import org.collisionsim.api.ProtocolFactory;

/**
 * A DTN plug-in: many messages from many sources, stored, carried and forwarded between drones that meet
 * ({@link DtnNode}), by the router its subclass names. It only talks: it never touches the flight, so a collision
 * is no failure of it (record them: {@code --collisions record}).
 */
public abstract class DtnPlugin implements ProtocolFactory {

    private final String name;
    private final String description;
    private final List<Parameter> parameters;

    DtnPlugin(String name, String description, List<Parameter> parameters) {
        this.name = name;
        this.description = description;
        this.parameters = parameters;
    }

    @Override
    public final String name() {
        return name;
    }

    @Override
    public final String description() {
        return description;
    }

    @Override
    public final List<Parameter> parameters() {
        return parameters;
    }

    /** The router its values ask for. */
    abstract Router router(ParameterValues values);

    @Override
    public final Protocol configure(Path file) throws InputException {
        ParameterValues v = Parameters.load(file, parameters);
        DtnSettings settings = DtnSettings.of(v);
        Router router = router(v);
        return new ConfiguredProtocol(name, v.asMap(), false, drone -> new DtnDrone(drone, settings, router));
    }
}
