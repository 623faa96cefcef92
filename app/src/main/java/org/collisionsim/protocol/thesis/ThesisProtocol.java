package org.collisionsim.protocol.thesis;

import java.util.Map;
import org.collisionsim.api.DroneContext;
import org.collisionsim.api.DroneProtocol;
import org.collisionsim.api.Protocol;

/** The thesis protocol configured for a run. */
final class ThesisProtocol implements Protocol {

    private final ProtocolConfig config;

    ThesisProtocol(ProtocolConfig config) {
        this.config = config;
    }

    @Override
    public String name() {
        return ThesisProtocolFactory.NAME;
    }

    @Override
    public Map<String, String> parameters() {
        return ProtocolConfigLoader.toProperties(config);
    }

    @Override
    public DroneProtocol create(DroneContext drone) {
        return new ThesisDrone(drone, config, ThesisDrone.THESIS);
    }
}
