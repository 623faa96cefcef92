package org.collisionsim.mission;

import java.nio.file.Path;
import java.util.List;

/**
 * A scenario folder read: the missions (drone ids 1..N in this order) and one speed per drone.
 *
 * @param name       the folder's name
 * @param folder     where it was read from
 * @param missions   one per drone
 * @param speedsMps  one per drone (at least as many as missions)
 */
public record Scenario(String name, Path folder, List<Mission> missions, List<Double> speedsMps) {

    public Scenario {
        missions = List.copyOf(missions);
        speedsMps = List.copyOf(speedsMps);
    }

    public int droneCount() {
        return missions.size();
    }

    /** The mission of drone {@code id} (1-based). */
    public Mission mission(int id) {
        return missions.get(id - 1);
    }

    public double speedMps(int id) {
        return speedsMps.get(id - 1);
    }
}
