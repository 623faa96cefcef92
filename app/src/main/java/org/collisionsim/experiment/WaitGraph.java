package org.collisionsim.experiment;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.DroneStats;
import org.collisionsim.report.Waits;

/**
 * Builds a run's {@link Waits} from samples of every drone's protocol view taken at a fixed period: a drone that
 * the protocol holds out of its mission while its view names another drone waits for that drone for the period.
 * Each drone waits for at most one other at a time, so the waits at one instant form a functional graph, whose
 * longest chain is found in time linear in the drones.
 */
final class WaitGraph {

    /** One drone at a sample: whether its protocol holds it, the drone it deals with (-1: none), its state. */
    record Sample(int droneId, boolean holding, int dealingWith, String state) {
    }

    private final double periodS;
    private final Map<Long, Double> secondsByEdge = new LinkedHashMap<>();
    private final Map<Integer, Integer> episodes = new LinkedHashMap<>();
    private final Map<Integer, Boolean> atRisk = new HashMap<>();
    private int longestChain;

    WaitGraph(double periodS) {
        this.periodS = periodS;
    }

    void sample(List<Sample> drones) {
        Map<Integer, Integer> waitsFor = new HashMap<>();
        for (Sample s : drones) {
            boolean risk = !s.state().isEmpty() && !s.state().equals(DroneStats.NORMAL);
            episodes.putIfAbsent(s.droneId(), 0);
            if (risk && !atRisk.getOrDefault(s.droneId(), false)) {
                episodes.merge(s.droneId(), 1, Integer::sum);
            }
            atRisk.put(s.droneId(), risk);
            if (s.holding() && s.dealingWith() >= 0 && s.dealingWith() != s.droneId()) {
                waitsFor.put(s.droneId(), s.dealingWith());
                secondsByEdge.merge(key(s.droneId(), s.dealingWith()), periodS, Double::sum);
            }
        }
        longestChain = Math.max(longestChain, longestChain(waitsFor));
    }

    /** The most drones on one path of the graph (a cycle counts its drones once). */
    static int longestChain(Map<Integer, Integer> waitsFor) {
        Map<Integer, Integer> length = new HashMap<>();
        int longest = 0;
        for (int start : waitsFor.keySet()) {
            // walk until a drone whose length is known, one that waits for nobody, or a drone seen on this walk
            List<Integer> path = new ArrayList<>();
            Map<Integer, Integer> onPath = new HashMap<>();
            Integer at = start;
            int tail = 0;
            while (at != null) {
                if (length.containsKey(at)) {
                    tail = length.get(at);
                    break;
                }
                if (onPath.containsKey(at)) {
                    // a cycle: each of its drones reaches all of them
                    int cycle = path.size() - onPath.get(at);
                    for (int i = onPath.get(at); i < path.size(); i++) {
                        length.put(path.get(i), cycle);
                    }
                    path = path.subList(0, onPath.get(at));
                    tail = cycle;
                    break;
                }
                onPath.put(at, path.size());
                path.add(at); // the last one waits for nobody, and is on the chain too
                at = waitsFor.get(at);
            }
            for (int i = path.size() - 1; i >= 0; i--) {
                tail = length.containsKey(path.get(i)) ? length.get(path.get(i)) : tail + 1;
                length.put(path.get(i), tail);
            }
            longest = Math.max(longest, length.get(start));
        }
        return longest;
    }

    Waits result() {
        List<Waits.Edge> edges = new ArrayList<>();
        secondsByEdge.forEach((k, s) -> edges.add(new Waits.Edge((int) (k >> 32), (int) (long) k,
                Math.round(s * 1000) / 1000.0)));
        return new Waits(edges, longestChain, episodes);
    }

    private static long key(int a, int b) {
        return ((long) a << 32) | (b & 0xFFFFFFFFL);
    }
}
