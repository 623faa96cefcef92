package org.collisionsim.protocol.thesis;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.InputException;
import org.collisionsim.api.Parameter;
import org.collisionsim.api.Parameters;
import org.collisionsim.api.Protocol;
import org.collisionsim.api.ProtocolFactory;

/** The thesis' beacon-based collision avoidance protocol (SPEC §8) as a plug-in: the simulator's default. */
public final class ThesisProtocolFactory implements ProtocolFactory {

    public static final String NAME = "thesis";

    private static final Map<String, String> DESCRIPTIONS = Map.ofEntries(
            Map.entry("beacon.periodMs", "Time between two beacons of one drone"),
            Map.entry("beacon.jitterMs", "Each beacon sent up to this much later than its period says (uniform, "
                    + "seeded): drones whose timers started together stop sending at the same instant"),
            Map.entry("beacon.perRenewal", "Beacons per recomputation of the predicted points"),
            Map.entry("beacon.expirationMs", "A received beacon older than this is dropped (t1)"),
            Map.entry("beacon.horizonMs", "How far into the future a beacon's predicted points reach"),
            Map.entry("beacon.hopMs", "Time between two consecutive predicted points"),
            Map.entry("beacon.minSpeedMps", "Below this speed a beacon carries the current position only"),
            Map.entry("beacon.maxPoints", "Most points in one beacon"),
            Map.entry("risk.distanceM", "Horizontal distance between two predicted points that is a risk"),
            Map.entry("risk.altitudeM", "Altitude difference between two predicted points that is a risk"),
            Map.entry("risk.timeMs", "Time difference between two predicted points that is a risk"),
            Map.entry("risk.maxDistanceM", "The farthest risk point from the drone that makes it act"),
            Map.entry("risk.checkPeriodMs", "Period of the risk and state checks"),
            Map.entry("safe.distanceM", "How far the lower-priority drone moves aside"),
            Map.entry("standStill.waitMs", "Stand-still wait"),
            Map.entry("overtake.checkMs", "Overtaking check time"),
            Map.entry("relisten.afterSolvingMs", "Re-listen time after a risk is solved"),
            Map.entry("deadlock.timeoutMs", "Global timeout before a deadlocked drone lands (G_timeout)"));

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public String description() {
        return "Beacon-based collision avoidance of the thesis (SPEC §8): predicted routes, stand still, move aside";
    }

    @Override
    public List<Parameter> parameters() {
        // The engine's collision keys are listed apart (its own file may still set them).
        return ProtocolConfigLoader.parameters(DESCRIPTIONS).stream()
                .filter(p -> Parameters.MEDIUM.stream().noneMatch(m -> m.key().equals(p.key()))).toList();
    }

    @Override
    public Protocol configure(Path file) throws InputException {
        return new ThesisProtocol(file == null ? ProtocolConfig.defaults() : ProtocolConfigLoader.load(file));
    }
}
