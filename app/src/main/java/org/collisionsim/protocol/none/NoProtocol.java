package org.collisionsim.protocol.none;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.InputException;
import org.collisionsim.api.DroneContext;
import org.collisionsim.api.DroneProtocol;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.Parameter;
import org.collisionsim.api.Parameters;
import org.collisionsim.api.Protocol;
import org.collisionsim.api.ProtocolFactory;

/** No protocol ({@code --protocol none}, or {@code off}): every drone is in normal flight all the test long. */
public final class NoProtocol implements ProtocolFactory {

    public static final String NAME = "none";

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public String description() {
        return "No protocol: the drones fly their missions and nothing else (the battery's runs without avoidance)";
    }

    @Override
    public List<Parameter> parameters() {
        return List.of();
    }

    @Override
    public Protocol configure(Path file) throws InputException {
        Parameters.load(file, List.of()); // a file may set the engine's collision keys, nothing else
        return new Run();
    }

    /** The run's protocol: nothing to configure, no radio. */
    private static final class Run implements Protocol {

        @Override
        public String name() {
            return NAME;
        }

        @Override
        public Map<String, String> parameters() {
            return Map.of();
        }

        @Override
        public boolean avoidsCollisions() {
            return false;
        }

        @Override
        public boolean usesRadio() {
            return false;
        }

        @Override
        public DroneProtocol create(DroneContext drone) {
            return untilNanos -> new DroneStats(Map.of(DroneStats.NORMAL,
                    (untilNanos - drone.testStartNanos()) / 1e9), Map.of());
        }
    }
}
