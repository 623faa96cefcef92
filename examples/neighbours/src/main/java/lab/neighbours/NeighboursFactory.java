package lab.neighbours;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.DroneContext;
import org.collisionsim.api.DroneProtocol;
import org.collisionsim.api.InputException;
import org.collisionsim.api.Parameter;
import org.collisionsim.api.ParameterValues;
import org.collisionsim.api.Parameters;
import org.collisionsim.api.Protocol;
import org.collisionsim.api.ProtocolFactory;

/** Every drone broadcasts where it is; each counts the time another drone is within a distance of it. */
public final class NeighboursFactory implements ProtocolFactory {

    static final List<Parameter> PARAMETERS = List.of(
            Parameter.number("hello.periodMs", Parameter.Type.MILLIS, "ms", "1000", 100, 60000,
                    "Time between two position broadcasts"),
            Parameter.number("near.distanceM", Parameter.Type.DECIMAL, "m", "150", 1, 10000,
                    "Another drone closer than this is near"));

    @Override
    public String name() {
        return "neighbours";
    }

    @Override
    public String description() {
        return "Broadcasts positions and measures how long other drones are near";
    }

    @Override
    public List<Parameter> parameters() {
        return PARAMETERS;
    }

    @Override
    public Protocol configure(Path file) throws InputException {
        ParameterValues values = Parameters.load(file, PARAMETERS);
        return new Protocol() {
            @Override
            public String name() {
                return "neighbours";
            }

            @Override
            public Map<String, String> parameters() {
                return values.asMap();
            }

            // it only watches: a collision is not its failure, so a battery records collisions and goes on
            @Override
            public boolean avoidsCollisions() {
                return false;
            }

            @Override
            public DroneProtocol create(DroneContext drone) {
                return new Neighbours(drone, values.millis("hello.periodMs"), values.decimal("near.distanceM"));
            }
        };
    }
}
