package org.collisionsim.battery;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.collisionsim.experiment.ExperimentListener;
import org.collisionsim.experiment.Outcome;
import org.collisionsim.experiment.RunControl;
import org.collisionsim.experiment.Runner;
import org.collisionsim.api.InputException;
import org.collisionsim.report.RunResult;

/**
 * Flies one run of a plan into its folder and logs it: the same work whether a local worker or a Slurm task
 * ({@code battery-task PLAN INDEX}) does it.
 */
public final class RunTask {

    /** What became of a run: its result, or why it has none. */
    public record Done(PlannedRun run, RunResult result, String failure) {
        public boolean ok() {
            return result != null && result.outcome().equals("completed");
        }
    }

    private final BatteryPlan plan;
    private final Path batteryDir;
    private final BatteryLog log;

    public RunTask(BatteryPlan plan, Path batteryDir) {
        this.plan = plan;
        this.batteryDir = batteryDir;
        this.log = new BatteryLog(batteryDir);
    }

    /**
     * Runs it; a run that cannot start (its port taken, its SITL binary gone) is a failure with a reason, not an
     * exception, so the rest of the battery goes on.
     */
    public Done run(PlannedRun r, ExperimentListener listener) throws InputException {
        return run(r, listener, RunControl.automatic(), null);
    }

    /**
     * Runs it under {@code control}; when {@code stop} (may be null) has stopped the battery and so interrupted the
     * run, its results are dropped (its summary.json removed, so it counts as missing) and it is logged as stopped.
     */
    Done run(PlannedRun r, ExperimentListener listener, RunControl control, BatteryStop stop) throws InputException {
        long start = System.nanoTime();
        try {
            RunResult result = new Runner().run(plan.spec(r, batteryDir), listener, control);
            if (stop != null && stop.stopped() && result.outcome().equals(Outcome.INTERRUPTED.label())) {
                Files.deleteIfExists(folder(r).resolve("summary.json"));
                String reason = "stopped (" + stop.reason() + ")";
                log.failed(r, reason, (System.nanoTime() - start) / 1e9);
                return new Done(r, null, reason);
            }
            log.finished(r, result, (System.nanoTime() - start) / 1e9);
            return new Done(r, result, null);
        } catch (IOException | RuntimeException e) {
            String reason = e.getMessage() == null ? e.toString() : e.getMessage();
            log.failed(r, reason, (System.nanoTime() - start) / 1e9);
            return new Done(r, null, reason);
        }
    }

    public Path folder(PlannedRun r) {
        return batteryDir.resolve(r.folder());
    }
}
