package org.collisionsim.experiment;

import java.nio.file.Path;
import java.util.Map;

/**
 * What a protocol on any drone may know of its run besides its own drone: how many fly, each mission's planned
 * speed, the seed its random numbers come from, the folder its result files go to.
 *
 * @param outDir null for a run that keeps no results (a benchmark's)
 */
record PluginRun(int droneCount, Map<Integer, Double> plannedSpeedsMps, long seed, Path outDir) {

    PluginRun {
        plannedSpeedsMps = Map.copyOf(plannedSpeedsMps);
    }
}
