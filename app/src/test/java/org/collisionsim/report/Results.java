package org.collisionsim.report;

import java.util.LinkedHashMap;
import java.util.List;
import org.collisionsim.link.ChannelReport;
import java.util.Map;

/** Run results with known numbers, built by hand. */
final class Results {

    private Results() {
    }

    /** Seconds per protocol state, in the order NORMAL, STAND_STILL, MOVING_ASIDE, GO_ON_PLEASE, PASSING_BY, EMERGENCY_LAND. */
    static Map<String, Double> states(double... s) {
        String[] names = {"NORMAL", "STAND_STILL", "MOVING_ASIDE", "GO_ON_PLEASE", "PASSING_BY", "EMERGENCY_LAND"};
        Map<String, Double> m = new LinkedHashMap<>();
        for (int i = 0; i < names.length; i++) {
            m.put(names[i], i < s.length ? s[i] : 0.0);
        }
        return m;
    }

    static DroneResult drone(int id, double flightS, Map<String, Double> states, List<TrackSample> track) {
        return new DroneResult(id, 10.0, flightS, true, 2, states, 1, false, track);
    }

    /** A run without the horizontal and vertical minimum separations, as results older than them read. */
    static RunResult run(String protocol, String outcome, String abortReason, List<DroneResult> drones,
                         List<CollisionRecord> collisions, double minSeparationM) {
        return run(protocol, outcome, abortReason, drones, collisions, minSeparationM, Double.NaN, Double.NaN);
    }

    static RunResult run(String protocol, String outcome, String abortReason, List<DroneResult> drones,
                         List<CollisionRecord> collisions, double minSeparationM, double minHorizontalSeparationM,
                         double minVerticalSeparationM) {
        Map<String, String> config = new LinkedHashMap<>();
        config.put("scenario", "missions/thesis/1-perpendicular");
        config.put("protocol", protocol);
        double duration = drones.stream().mapToDouble(DroneResult::flightTimeS).max().orElse(0);
        return new RunResult("1-perpendicular", "emulated", protocol, 30, 7, outcome, abortReason, duration, drones,
                collisions, minSeparationM, minHorizontalSeparationM, minVerticalSeparationM, protocol.equals("on") ? new BeaconStats(100, 98, 1, 1, 2, ChannelReport.NONE)
                        : BeaconStats.NONE, config, List.of(), null, Waits.NONE);
    }
}
