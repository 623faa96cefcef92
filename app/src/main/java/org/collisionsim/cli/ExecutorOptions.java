package org.collisionsim.cli;

import picocli.CommandLine.Option;

/** Where and how a battery's runs are carried out: here on J workers, or as a Slurm job array. */
final class ExecutorOptions {

    @Option(names = "--executor", paramLabel = "local|slurm", defaultValue = "local",
            description = "Run here (default) or submit one Slurm job array (sbatch) whose tasks run "
                    + "'battery-task PLAN INDEX'; then 'battery-report DIR'.")
    String executor;

    @Option(names = "--jobs", paramLabel = "J",
            description = "Runs at once in this JVM (local executor; default: the number of cores).")
    Integer jobs;

    @Option(names = "--partition", paramLabel = "P", description = "Slurm partition (default: the cluster's).")
    String partition;

    @Option(names = "--array-size", paramLabel = "K",
            description = "At most K tasks of the Slurm array at once (sbatch --array=...%%K; default: no limit).")
    Integer arraySize;

    @Option(names = "--verbose",
            description = "Print every run's phases, waypoints and events (prefixed by the run) instead of a "
                    + "progress bar.")
    boolean verbose;
}
