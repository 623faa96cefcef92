package org.collisionsim.protocol.dtn;

import java.nio.file.Path;
import java.util.List;
import org.collisionsim.api.InputException;
import org.collisionsim.api.ConfiguredProtocol;
import org.collisionsim.api.Parameter;
import org.collisionsim.api.ParameterValues;
import org.collisionsim.api.Parameters;
import org.collisionsim.api.Protocol;
import org.collisionsim.api.ProtocolFactory;

/**
 * Message dissemination by store-and-forward (epidemic DTN), the thesis' own example of what else the simulator
 * is for: drone {@code message.source} makes one message when the test starts; every drone says every period
 * whether it holds it, and a holder that heard a drone without it since its previous turn broadcasts it. Each
 * drone reports when it got the message. It never touches the flight.
 */
public final class DtnFactory implements ProtocolFactory {

    public static final String NAME = "dtn";

    static final List<Parameter> PARAMETERS = List.of(
            Parameter.number("hello.periodMs", Parameter.Type.MILLIS, "ms", "1000", 10, 600_000,
                    "Time between two hellos (whether a drone holds the message) of a drone"),
            Parameter.number("message.source", Parameter.Type.INTEGER, "", "1", 1, 65535,
                    "The drone that makes the message when the test starts"),
            Parameter.number("message.bytes", Parameter.Type.INTEGER, "B", "1000", 0,
                    Dissemination.MAX_MESSAGE_BYTES, "Size of the message's body"));

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public String description() {
        return "Store-and-forward (epidemic DTN) dissemination of one message from a drone to every other; "
                + "reports when each got it";
    }

    @Override
    public List<Parameter> parameters() {
        return PARAMETERS;
    }

    @Override
    public Protocol configure(Path file) throws InputException {
        ParameterValues v = Parameters.load(file, PARAMETERS);
        return new ConfiguredProtocol(NAME, v.asMap(), false, drone -> new DtnDrone(drone,
                new Dissemination(drone.droneId(), (int) v.integer("message.source"), (int) v.integer("message.bytes")),
                v.millis("hello.periodMs")));
    }
}
