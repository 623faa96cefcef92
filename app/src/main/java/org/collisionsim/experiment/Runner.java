package org.collisionsim.experiment;

import java.io.IOException;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.FutureTask;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.InputException;
import org.collisionsim.mission.MissionItem;
import org.collisionsim.mission.Scenario;
import org.collisionsim.report.ProtocolStates;
import org.collisionsim.report.ReportWriter;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.VehicleBackend;
import org.collisionsim.clock.SimScheduler;
import org.collisionsim.vehicle.emulator.EmulatedBackend;
import org.collisionsim.vehicle.emulator.EmulatorOptions;
import org.collisionsim.vehicle.sitl.SitlBackend;
import org.collisionsim.vehicle.vagrant.VagrantBackend;

/** Runs one {@link RunSpec} ({@link RunAssembly} puts it together) and writes its results. */
public final class Runner {

    /** The SITL defaults file, in config/. */
    public static final String SITL_DEFAULTS = "sitl-defaults.param";

    /** Makes a run's vehicle backend (tests wrap the real one to reach its vehicles). */
    interface Backends {
        VehicleBackend create(RunSpec spec, SimScheduler scheduler) throws InputException;
    }

    /** How often the caller looks whether its run's loop thread is stuck. */
    private static final long WAIT_MS = 200;

    private final ReportWriter writer = new ReportWriter();
    private final Backends backends;

    public Runner() {
        this(Runner::backend);
    }

    Runner(Backends backends) {
        this.backends = backends;
    }

    public RunResult run(RunSpec spec, ExperimentListener listener) throws InputException, IOException {
        return run(spec, listener, RunControl.automatic());
    }

    /** A run whose take-off, test start and stop are decided by {@code control} (the desktop). */
    public RunResult run(RunSpec spec, ExperimentListener listener, RunControl control)
            throws InputException, IOException {
        RunAssembly.check(spec);
        ReportWriter.checkWritable(spec.outDir()); // before anything flies, not after the flight
        try (RunAssembly run = new RunAssembly(spec, backends, listener, control)) {
            RunResult result = fly(run, spec.scenario().name());
            writer.write(result, routes(spec), spec.outDir());
            Map<Integer, List<ProtocolStates.Change>> states = run.experiment().protocolStates();
            if (!states.isEmpty()) {
                ProtocolStates.write(states, spec.outDir()); // the replay colours drones by them
            }
            return result;
        }
    }

    /**
     * Flies the assembled run on a thread of its own, the run's loop thread, and waits for it: a plug-in callback
     * that the watchdog stopped but that never returns would hold that thread for good, so it is then abandoned.
     */
    static RunResult fly(RunAssembly run, String name) throws RunAbandoned {
        FutureTask<RunResult> flight = new FutureTask<>(run.experiment()::run);
        Thread loop = new Thread(flight, "run-" + name);
        loop.setDaemon(true); // an abandoned one must not keep the JVM alive
        loop.start();
        while (true) {
            try {
                return flight.get(WAIT_MS, TimeUnit.MILLISECONDS);
            } catch (TimeoutException e) {
                if (run.watchdog().stuck()) {
                    throw new RunAbandoned(run.watchdog().verdict() + ", and did not return when interrupted: the "
                            + "run was abandoned, its vehicles stopped, no results written");
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new RunAbandoned("interrupted while the run flew");
            } catch (ExecutionException e) {
                if (e.getCause() instanceof RuntimeException re) {
                    throw re;
                }
                if (e.getCause() instanceof Error err) {
                    throw err;
                }
                throw new IllegalStateException(e.getCause());
            }
        }
    }

    /** The mission of each of the first {@code drones} drones, as uploaded, by id. */
    static Map<Integer, List<MissionItem>> uploads(Scenario scenario, int drones) {
        Map<Integer, List<MissionItem>> m = new LinkedHashMap<>();
        for (int id = 1; id <= drones; id++) {
            m.put(id, Experiment.upload(scenario.mission(id)));
        }
        return m;
    }

    private static Map<Integer, List<GeoPoint>> routes(RunSpec spec) {
        Map<Integer, List<GeoPoint>> m = new LinkedHashMap<>();
        for (int id = 1; id <= spec.experiment().drones(); id++) {
            m.put(id, Experiment.route(spec.scenario().mission(id)));
        }
        return m;
    }

    static VehicleBackend backend(RunSpec spec, SimScheduler scheduler) throws InputException {
        return switch (spec.backend()) {
            case EmulatedBackend.NAME -> emulator(spec, scheduler, EmulatorOptions.arduCopter357());
            case SitlBackend.NAME -> new SitlBackend(spec.sitlBinary(), spec.configDir().resolve(SITL_DEFAULTS),
                    spec.outDir(), spec.experiment().speedup(), spec.experiment().wind(), spec.vehicles().mavproxy());
            case VagrantBackend.NAME -> {
                if (spec.vehicles().vagrant() == null) {
                    throw new InputException("--backend vagrant: give the folder of drone VMs with --vm-dir DIR");
                }
                yield new VagrantBackend(spec.vehicles().vagrant(), spec.experiment().drones(), spec.outDir(),
                        spec.experiment().speedup(), System.out);
            }
            default -> throw new InputException("--backend: unknown backend '" + spec.backend()
                    + "' (emulated, sitl, vagrant)");
        };
    }

    /** The built-in emulator with the run's wind, GPS noise and MAVLink faults, on its event loop. */
    static EmulatedBackend emulator(RunSpec spec, SimScheduler scheduler, EmulatorOptions base) {
        EmulatorOptions options = base.withWind(spec.experiment().wind(), spec.experiment().seed())
                .withGpsNoise(spec.experiment().gpsNoiseM());
        return new EmulatedBackend(scheduler, options, RunAssembly.MAVLINK_LATENCY, spec.experiment().mavlinkFaults(),
                spec.experiment().seed());
    }
}
