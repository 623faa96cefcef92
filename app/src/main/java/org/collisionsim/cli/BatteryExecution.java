package org.collisionsim.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import me.tongfei.progressbar.ConsoleProgressBarConsumer;
import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;
import org.collisionsim.battery.BatteryLog;
import org.collisionsim.battery.BatteryPlan;
import org.collisionsim.battery.BatteryResults;
import org.collisionsim.battery.LocalExecutor;
import org.collisionsim.battery.PlannedRun;
import org.collisionsim.battery.RunLogs;
import org.collisionsim.battery.RunTask;
import org.collisionsim.battery.SlurmExecutor;
import org.collisionsim.experiment.ConsoleProgress;
import org.collisionsim.experiment.ExperimentListener;
import org.collisionsim.api.InputException;
import org.collisionsim.vehicle.vagrant.VagrantBackend;

/**
 * Carries out runs of a battery's plan with the executor the options name, then (local) reports the folder:
 * shared by {@code battery} and {@code battery-resume}.
 */
final class BatteryExecution {

    private final ExecutorOptions options;

    BatteryExecution(ExecutorOptions options) {
        this.options = options;
    }

    /** Checks the options before anything is written. */
    void check() throws InputException {
        if (!options.executor.equals("local") && !options.executor.equals(SlurmExecutor.NAME)) {
            throw new InputException("--executor: expected local or slurm, got '" + options.executor + "'");
        }
        if (options.jobs != null) {
            LocalExecutor.checkJobs(options.jobs);
        }
        if (options.arraySize != null && options.arraySize < 1) {
            throw new InputException("--array-size: must be at least 1, got " + options.arraySize);
        }
        if (options.partition != null && !options.partition.matches("[A-Za-z0-9_.,-]+")) {
            throw new InputException("--partition: not a partition name: '" + options.partition + "'");
        }
    }

    /**
     * Checks the options against the plan's vehicles, before the plan is written or resumed: a fleet of VMs is this
     * machine's and flies one run at a time, and runs at once cannot share one controller port.
     */
    void checkFor(String backend, int port) throws InputException {
        boolean vms = VagrantBackend.NAME.equals(backend);
        if (vms && options.executor.equals(SlurmExecutor.NAME)) {
            throw new InputException("--executor slurm: the drone VMs are this machine's; fly a vagrant battery "
                    + "with the local executor");
        }
        if (vms && options.jobs != null && options.jobs > 1) {
            throw new InputException("--jobs: a fleet of VMs flies one run at a time (--backend vagrant), got "
                    + options.jobs);
        }
        if (options.executor.equals("local")) {
            LocalExecutor.checkPort(port, jobs(backend));
        }
    }

    /** Runs at once: --jobs, else one per core; one on a fleet of VMs. */
    int jobs(String backend) {
        return LocalExecutor.jobsOn(backend, options.jobs != null ? options.jobs
                : Runtime.getRuntime().availableProcessors());
    }

    /** Runs (or submits) these runs of the plan; returns the exit code. */
    int execute(BatteryPlan plan, Path dir, List<PlannedRun> runs) throws InputException, IOException,
            InterruptedException {
        if (options.executor.equals(SlurmExecutor.NAME)) {
            String job = new SlurmExecutor(options.partition, options.arraySize).submit(dir, runs);
            System.out.println("collisionsim: submitted " + runs.size() + " runs as Slurm job array " + job
                    + "; when it has ended: collisionsim battery-report " + dir);
            return 0;
        }
        runLocally(plan, dir, runs);
        return report(plan, dir);
    }

    private void runLocally(BatteryPlan plan, Path dir, List<PlannedRun> runs) throws InputException,
            InterruptedException {
        int jobs = jobs(plan.backend());
        System.out.println("collisionsim: " + runs.size() + " runs on " + Math.min(jobs, runs.size())
                + " workers; one line per run in " + dir.resolve(BatteryLog.FILE));
        RunTask task = new RunTask(plan, dir);
        AtomicInteger failures = new AtomicInteger();
        RunLogs runLogs = new RunLogs(task);
        ProgressBar bar = options.verbose ? null : new ProgressBarBuilder().setTaskName("battery")
                .setInitialMax(runs.size()).setStyle(ProgressBarStyle.ASCII).setUpdateIntervalMillis(1000)
                .setConsumer(new ConsoleProgressBarConsumer(System.err)).build();
        try {
            new LocalExecutor(jobs).run(task, runs, r -> listener(r, runLogs), done -> {
                runLogs.close(done.run());
                if (!done.ok()) {
                    failures.incrementAndGet();
                }
                if (bar != null) {
                    bar.step();
                    bar.setExtraMessage(failures.get() + " not completed");
                } else {
                    System.out.println(done.run().label() + ": " + (done.result() != null ? done.result().outcome()
                            : "FAILED: " + done.failure()));
                }
            });
        } finally {
            if (bar != null) {
                bar.close();
            }
            runLogs.close();
        }
    }

    /** --verbose: the console, prefixed by the run; else run.log in the run's folder. */
    private ExperimentListener listener(PlannedRun r, RunLogs logs) {
        return options.verbose ? new ConsoleProgress(System.out, r.label() + ": ") : logs.open(r);
    }

    /** Builds battery.txt/json (and the histograms) from the folder, prints the table; returns the exit code. */
    static int report(BatteryPlan plan, Path dir) throws IOException {
        BatteryResults results = BatteryResults.collect(plan, dir);
        results.write(dir);
        System.out.println();
        System.out.print(Files.readString(dir.resolve("battery.txt")));
        System.out.println("\nResults written to " + dir);
        return results.exitCode();
    }
}
