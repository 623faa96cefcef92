package org.collisionsim.experiment;

import java.util.List;
import java.util.Map;
import org.collisionsim.api.GeoPoint;

/**
 * What does not change during a run, told once before the vehicles start: enough to draw the scenario.
 *
 * @param missions           per drone id, the positions of its uploaded mission in order (home first, altitude
 *                           relative to home)
 * @param speedsMps          per drone id, its mission speed
 * @param collisionDistanceM two drones closer than this collide (the safety circle)
 * @param configuration      every value the run uses, as in the results
 */
public record RunInfo(String scenario, String backend, String protocol, Map<Integer, List<GeoPoint>> missions,
                      Map<Integer, Double> speedsMps, double collisionDistanceM, Map<String, String> configuration) {

    public RunInfo {
        missions = Map.copyOf(missions);
        speedsMps = Map.copyOf(speedsMps);
        configuration = Map.copyOf(configuration);
    }
}
