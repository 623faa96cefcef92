package org.collisionsim.protocol.orca;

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
 * ORCA, optimal reciprocal collision avoidance (van den Berg, Guy, Lin and Manocha, "Reciprocal n-Body Collision
 * Avoidance", ISRR 2009), decentralised on the beacons' positions and velocities, flown with velocity orders: a
 * baseline beside the thesis' protocol.
 */
public final class OrcaFactory implements ProtocolFactory {

    public static final String NAME = "orca";

    static final List<Parameter> PARAMETERS = List.of(
            Parameter.number("orca.beaconPeriodMs", Parameter.Type.MILLIS, "ms", "200", 20, 10_000,
                    "How often a drone broadcasts its position and velocity"),
            Parameter.number("orca.periodMs", Parameter.Type.MILLIS, "ms", "200", 20, 10_000,
                    "How often a drone computes its ORCA velocity"),
            Parameter.number("orca.neighbourRangeM", Parameter.Type.DECIMAL, "m", "100", 1, 10_000,
                    "Neighbours heard within this horizontal distance constrain the velocity"),
            Parameter.number("orca.timeHorizonS", Parameter.Type.DECIMAL, "s", "5", 0.1, 600,
                    "ORCA's time horizon: conflicts further ahead are ignored"),
            Parameter.number("orca.radiusM", Parameter.Type.DECIMAL, "m", "4", 0.1, 1000,
                    "Each drone's radius: two drones keep their centres 2 x this apart"),
            Parameter.number("orca.maxSpeedMps", Parameter.Type.DECIMAL, "m/s", "0", 0, 100,
                    "The largest speed ORCA may choose; 0: the drone's planned speed"),
            Parameter.number("orca.engageMps", Parameter.Type.DECIMAL, "m/s", "0.5", 0, 100,
                    "The drone leaves its mission when ORCA's velocity differs from the preferred one by more"),
            Parameter.number("orca.reorderMps", Parameter.Type.DECIMAL, "m/s", "0.2", 0, 100,
                    "A new velocity order only when ORCA's velocity changed by more than this"),
            Parameter.number("orca.orderIntervalMs", Parameter.Type.MILLIS, "ms", "0", 0, 60_000,
                    "At least this long between two velocity orders of one avoidance"),
            Parameter.number("orca.releaseS", Parameter.Type.DECIMAL, "s", "2", 0, 600,
                    "The drone resumes its mission once its preferred velocity was feasible this long"));

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public String description() {
        return "ORCA (van den Berg et al. 2009): reciprocal velocity obstacles on beaconed positions and velocities, "
                + "flown with velocity orders";
    }

    @Override
    public List<Parameter> parameters() {
        return PARAMETERS;
    }

    @Override
    public Protocol configure(Path file) throws InputException {
        ParameterValues v = Parameters.load(file, PARAMETERS);
        OrcaSettings s = new OrcaSettings(v.millis("orca.beaconPeriodMs"), v.millis("orca.periodMs"),
                v.decimal("orca.neighbourRangeM"), v.decimal("orca.timeHorizonS"), v.decimal("orca.radiusM"),
                v.decimal("orca.maxSpeedMps"), v.decimal("orca.engageMps"), v.decimal("orca.reorderMps"), v.millis("orca.orderIntervalMs"),
                v.decimal("orca.releaseS"));
        return new ConfiguredProtocol(NAME, v.asMap(), true, drone -> new OrcaDrone(drone, s));
    }
}
