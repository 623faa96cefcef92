package org.collisionsim.battery;

/**
 * One run of a battery's plan.
 *
 * @param index       its place in the plan, 0-based: the Slurm array index
 * @param scenario    the scenario's name (its folder's name)
 * @param scenarioDir the scenario folder, absolute (a cluster's nodes share it)
 * @param protocol    with the avoidance protocol (collisions stop the run) or without it (only recorded)
 * @param seed        the run's seed; the pair with and without avoidance of one seed share it
 * @param folder      its results folder, relative to the battery's folder
 */
public record PlannedRun(int index, String scenario, String scenarioDir, boolean protocol, long seed, String folder) {

    /** One line naming the run, e.g. {@code #3 2-head-on seed 7 with avoidance}. */
    public String label() {
        return "#" + index + " " + scenario + " seed " + seed + (protocol ? " with" : " without") + " avoidance";
    }
}
