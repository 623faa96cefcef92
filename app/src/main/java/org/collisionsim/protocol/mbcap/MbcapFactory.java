package org.collisionsim.protocol.mbcap;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.InputException;
import org.collisionsim.api.ConfiguredProtocol;
import org.collisionsim.api.Parameter;
import org.collisionsim.api.ParameterValues;
import org.collisionsim.api.Parameters;
import org.collisionsim.api.Protocol;
import org.collisionsim.api.ProtocolFactory;
import org.collisionsim.protocol.thesis.CollisionDetector;
import org.collisionsim.protocol.thesis.ProtocolConfig;
import org.collisionsim.protocol.thesis.ProtocolConfigLoader;
import org.collisionsim.protocol.thesis.RiskCheck;
import org.collisionsim.protocol.thesis.SafePoint;
import org.collisionsim.protocol.thesis.ThesisDrone;
import org.collisionsim.protocol.thesis.ThesisProtocolFactory;

/**
 * MBCAP v2 (Fabra et al., Sensors 2019, 19(10):2404), the thesis protocol's published successor, on the thesis'
 * state machine: the distance at which a risk is acted upon grows with the drone's speed instead of a fixed 90 m,
 * beacons are smaller (a shorter horizon, so fewer points), the move-aside distance is smaller, and the safe
 * position also keeps clear of the shortcut the flight controller flies around each waypoint.
 */
public final class MbcapFactory implements ProtocolFactory {

    public static final String NAME = "mbcap";
    /** The speed a risk is judged at is the highest of this window (longer than a stand-still wait and a stop). */
    private static final long SPEED_WINDOW_NANOS = 30_000_000_000L;

    /** The thesis keys whose default MBCAP v2 changes. */
    private static final Map<String, String> DEFAULTS = Map.of(
            "beacon.horizonMs", "10000",
            "beacon.maxPoints", "21",
            "safe.distanceM", "6",
            "risk.maxDistanceM", "90");

    private static final List<Parameter> OWN = List.of(
            Parameter.number("risk.reactionTimeMs", Parameter.Type.MILLIS, "ms", "2000", 0, 60_000,
                    "Time before a risk is acted upon: a risk check period and a beacon renewal"),
            Parameter.number("risk.decelerationMps2", Parameter.Type.DECIMAL, "m/s2", "2.5", 0.1, 20,
                    "Braking of a stopping drone"),
            Parameter.number("risk.marginM", Parameter.Type.DECIMAL, "m", "20", 0, 1000,
                    "Added to the stopping distance; also the risk distance of a drone standing still"),
            Parameter.number("safe.cornerCutM", Parameter.Type.DECIMAL, "m", "15", 0, 1000,
                    "How far before and after a waypoint the flight controller starts and ends its turn"));

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public String description() {
        return "MBCAP v2 (Fabra et al. 2019): the thesis protocol with a speed-dependent risk distance, smaller "
                + "beacons and move-aside, smoothed-corner safe points";
    }

    @Override
    public List<Parameter> parameters() {
        List<Parameter> out = new ArrayList<>();
        for (Parameter p : new ThesisProtocolFactory().parameters()) {
            String d = DEFAULTS.get(p.key());
            out.add(d == null ? p : new Parameter(p.key(), p.group(), p.type(), p.unit(), d, p.min(), p.max(),
                    p.key().equals("risk.maxDistanceM") ? "The risk distance never exceeds this" : p.description()));
        }
        out.addAll(OWN);
        return out;
    }

    @Override
    public Protocol configure(Path file) throws InputException {
        ParameterValues v = Parameters.load(file, parameters());
        Map<String, String> thesisKeys = new LinkedHashMap<>(v.asMap());
        OWN.forEach(p -> thesisKeys.remove(p.key()));
        ProtocolConfig config = ProtocolConfigLoader.fromProperties(thesisKeys);
        RiskDistance risk = new RiskDistance(v.millis("risk.reactionTimeMs"), v.decimal("risk.decelerationMps2"),
                v.decimal("risk.marginM"), config.maxDistanceToRiskM());
        double cornerCutM = v.decimal("safe.cornerCutM");
        ThesisDrone.Detectors detectors = (drone, c, actions) -> {
            RecentSpeed speed = new RecentSpeed(SPEED_WINDOW_NANOS);
            return new CollisionDetector(drone.droneId(), c, actions,
                    new RiskCheck(c, () -> risk.metres(speed.update(drone.nowNanos(), drone.state().groundSpeedMps()))),
                    new SafePoint(c.safeDistanceM(), cornerCutM));
        };
        return new ConfiguredProtocol(NAME, v.asMap(), true, drone -> new ThesisDrone(drone, config, detectors));
    }
}
