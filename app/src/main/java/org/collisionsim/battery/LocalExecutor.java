package org.collisionsim.battery;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.Consumer;
import java.util.function.Function;
import org.collisionsim.experiment.ExperimentListener;
import org.collisionsim.experiment.RunControl;
import org.collisionsim.api.InputException;
import org.collisionsim.vehicle.vagrant.VagrantBackend;

/**
 * Runs a plan's runs on J worker threads of this JVM. Each run has its own event loop (on its worker thread),
 * in-memory radio, emulator or SITL processes and controller, so runs share nothing but the CPU.
 */
public final class LocalExecutor {

    private final int jobs;

    public LocalExecutor(int jobs) {
        if (jobs < 1) {
            throw new IllegalArgumentException("jobs must be at least 1: " + jobs);
        }
        this.jobs = jobs;
    }

    /** {@code --jobs}: 1..1024 runs at once. */
    public static int checkJobs(long jobs) throws InputException {
        if (jobs < 1 || jobs > 1024) {
            throw new InputException("--jobs: must be 1..1024, got " + jobs);
        }
        return (int) jobs;
    }

    /** Runs at once on this backend: a fleet of VMs flies one run at a time, any other as many as asked. */
    public static int jobsOn(String backend, int requested) {
        return VagrantBackend.NAME.equals(backend) ? 1 : requested;
    }

    /** Runs at once cannot share one controller port (a fixed {@code --port}). */
    public static void checkPort(int port, int jobs) throws InputException {
        if (port != 0 && jobs > 1) {
            throw new InputException("--port " + port + ": runs at once cannot share one port; give --jobs 1 or "
                    + "--port 0");
        }
    }

    /**
     * @param listeners what each run reports to (a run log, or the console with --verbose)
     * @param finished  told of every run as it ends, from the worker's thread
     */
    public List<RunTask.Done> run(RunTask task, List<PlannedRun> runs,
                                  Function<PlannedRun, ExperimentListener> listeners,
                                  Consumer<RunTask.Done> finished) throws InputException, InterruptedException {
        return run(task, runs, listeners, finished, new BatteryStop());
    }

    /**
     * The same, stoppable: once {@code stop} is stopped the runs not started are skipped (a {@link RunTask.Done}
     * with a failure, not told to {@code finished}) and the runs under way land and end without results.
     */
    public List<RunTask.Done> run(RunTask task, List<PlannedRun> runs,
                                  Function<PlannedRun, ExperimentListener> listeners,
                                  Consumer<RunTask.Done> finished, BatteryStop stop)
            throws InputException, InterruptedException {
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(jobs, Math.max(1, runs.size())), r -> {
            Thread t = new Thread(r, "battery-worker");
            t.setDaemon(true);
            return t;
        });
        try {
            List<Future<RunTask.Done>> futures = new ArrayList<>();
            for (PlannedRun r : runs) {
                futures.add(pool.submit(() -> {
                    RunControl control = stop.begin();
                    if (control == null) {
                        return new RunTask.Done(r, null, "not started (" + stop.reason() + ")");
                    }
                    try {
                        RunTask.Done done = task.run(r, listeners.apply(r), control, stop);
                        finished.accept(done);
                        return done;
                    } finally {
                        stop.end(control);
                    }
                }));
            }
            List<RunTask.Done> out = new ArrayList<>();
            for (Future<RunTask.Done> f : futures) {
                out.add(get(f));
            }
            return out;
        } finally {
            pool.shutdownNow();
        }
    }

    private static RunTask.Done get(Future<RunTask.Done> f) throws InputException, InterruptedException {
        try {
            return f.get();
        } catch (ExecutionException e) {
            if (e.getCause() instanceof InputException ie) {
                throw ie;
            }
            throw new IllegalStateException(e.getCause());
        }
    }
}
