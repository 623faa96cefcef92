package lab.layers;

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

/**
 * Vertical separation by layers: a drone with a higher-id drone near climbs one layer above it.
 *
 * <p>Why the defaults: two drones closing head-on at 20 m/s (10 m/s each) from 100 m meet in 5 s, and ArduCopter
 * climbs at most 2.5 m/s, so a 5 m layer is reached with time to spare (a beacon every 200 ms adds little). The
 * collision volume for vertical studies is a 5 m radius by 3 m half-height cylinder ({@code collision.altitudeM = 3},
 * docs/protocols.md), so drones one 5 m layer apart pass clear of each other's. Counted drones stay counted up to
 * 120 m, so that a drone hovering about 100 m away does not send its neighbour up and down.
 */
public final class AltitudeLayersFactory implements ProtocolFactory {

    static final List<Parameter> PARAMETERS = List.of(
            Parameter.number("layers.beaconPeriodMs", Parameter.Type.MILLIS, "ms", "200", 20, 10000,
                    "Time between two beacons (id, position, layer)"),
            Parameter.number("layers.climbWithinM", Parameter.Type.DECIMAL, "m", "100", 1, 10000,
                    "A higher-id drone closer than this (horizontally) is counted"),
            Parameter.number("layers.backBeyondM", Parameter.Type.DECIMAL, "m", "120", 1, 10000,
                    "A counted drone stays counted until it is farther than this"),
            Parameter.number("layers.spacingM", Parameter.Type.DECIMAL, "m", "5", 1, 100,
                    "Height of one layer above the mission's altitude"));

    @Override
    public String name() {
        return "altitude-layers";
    }

    @Override
    public String description() {
        return "Vertical separation: a drone climbs one layer above the higher-id drones near it";
    }

    @Override
    public List<Parameter> parameters() {
        return PARAMETERS;
    }

    @Override
    public Protocol configure(Path file) throws InputException {
        ParameterValues values = Parameters.load(file, PARAMETERS);
        double climbWithinM = values.decimal("layers.climbWithinM");
        double backBeyondM = values.decimal("layers.backBeyondM");
        if (backBeyondM < climbWithinM) {
            throw new InputException(file, "layers.backBeyondM (" + backBeyondM
                    + ") must not be less than layers.climbWithinM (" + climbWithinM + ")");
        }
        return new Protocol() {
            @Override
            public String name() {
                return "altitude-layers";
            }

            @Override
            public Map<String, String> parameters() {
                return values.asMap();
            }

            // it is there to keep drones apart: a collision is its failure
            @Override
            public boolean avoidsCollisions() {
                return true;
            }

            @Override
            public DroneProtocol create(DroneContext drone) {
                return new AltitudeLayers(drone, values.millis("layers.beaconPeriodMs"), climbWithinM, backBeyondM,
                        values.decimal("layers.spacingM"));
            }
        };
    }
}
