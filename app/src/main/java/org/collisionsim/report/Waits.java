package org.collisionsim.report;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Where a run's avoidance cost came from: how long each drone was held out of its mission by its protocol while
 * dealing with another drone (the protocol's view names it), the longest chain of such waits at any instant (1
 * waits for 2, which waits for 3: 3 drones), and how many risk episodes each drone had (entries into a protocol
 * state other than NORMAL).
 *
 * @param edges          who waited for whom, for how long, in the order first seen
 * @param longestChain   the most drones in one chain of waits at one instant (0: nobody waited)
 * @param riskEpisodes   per drone id, its risk episodes
 */
public record Waits(List<Edge> edges, int longestChain, Map<Integer, Integer> riskEpisodes) {

    public static final Waits NONE = new Waits(List.of(), 0, Map.of());

    /** Drone {@code droneId} waited for drone {@code forId} during {@code seconds} of the test in all. */
    public record Edge(int droneId, int forId, double seconds) {
    }

    public Waits {
        edges = List.copyOf(edges);
        riskEpisodes = Collections.unmodifiableMap(new LinkedHashMap<>(riskEpisodes));
    }

    public int totalRiskEpisodes() {
        return riskEpisodes.values().stream().mapToInt(Integer::intValue).sum();
    }
}
