package org.collisionsim.experiment;

import java.io.IOException;
import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import org.collisionsim.avoidance.BeaconExchange;
import org.collisionsim.avoidance.Broker;
import org.collisionsim.avoidance.CollisionCheck;
import org.collisionsim.clock.ScaledClock;
import org.collisionsim.clock.SimScheduler;
import org.collisionsim.clock.VirtualTime;
import org.collisionsim.clock.WallScheduler;
import org.collisionsim.geo.GeoPoint;
import org.collisionsim.geo.Utm;
import org.collisionsim.mavlink.MavController;
import org.collisionsim.mavlink.MavControllerConfig;
import org.collisionsim.mission.InputException;
import org.collisionsim.mission.MissionItem;
import org.collisionsim.mission.Scenario;
import org.collisionsim.report.ProtocolStates;
import org.collisionsim.report.ReportWriter;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.VehicleBackend;
import org.collisionsim.vehicle.emulator.EmulatedBackend;
import org.collisionsim.vehicle.emulator.EmulatorOptions;
import org.collisionsim.vehicle.emulator.VirtualEmulatedBackend;
import org.collisionsim.vehicle.sitl.SitlBackend;
import org.collisionsim.vehicle.vagrant.VagrantBackend;

/** Assembles one run from a {@link RunSpec} (clock, backend, controller, protocol), runs it and writes its results. */
public final class Runner {

    /** The SITL defaults file, in config/. */
    public static final String SITL_DEFAULTS = "sitl-defaults.param";
    /** A plug-in callback running longer than this (wall time) is taken as blocked. */
    static final Duration CALLBACK_LIMIT = Duration.ofSeconds(3);
    /** A MAVLink frame's trip each way on virtual time, as over loopback UDP to a local vehicle. */
    static final Duration MAVLINK_LATENCY = Duration.ofMillis(1);

    /** Makes a run's vehicle backend (tests wrap the real one to reach its vehicles). */
    interface Backends {
        VehicleBackend create(RunSpec spec, SimScheduler scheduler) throws InputException;
    }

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
        if (SitlBackend.NAME.equals(spec.backend()) && spec.experiment().drones() > SitlBackend.MAX_DRONES) {
            throw new InputException("--drones: SITL flies at most " + SitlBackend.MAX_DRONES
                    + " drones (8-bit MAVLink system ids), the scenario has " + spec.experiment().drones());
        }
        if (spec.experiment().gpsNoiseM() > 0 && !EmulatedBackend.NAME.equals(spec.backend())) {
            // SITL 3.5.7's SIM_GPS_NOISE is a slow sine on the altitude only (docs/batteries.md)
            throw new InputException("--gps-noise: the built-in emulator's; a " + spec.backend()
                    + " vehicle's GPS is its own (SITL 3.5.7 has no horizontal GPS noise)");
        }
        ReportWriter.checkWritable(spec.outDir()); // before anything flies, not after the flight
        boolean virtual = spec.experiment().virtual();
        if (virtual && !EmulatedBackend.NAME.equals(spec.backend())) {
            throw new InputException("--clock virtual: only the built-in emulator runs on virtual time; "
                    + spec.backend() + " vehicles keep their own time (use --clock scaled)");
        }
        if (!virtual && !spec.experiment().mavlinkFaults().none()) {
            throw new InputException("--mavlink-fault: faults are injected on virtual time's in-memory links "
                    + "(the emulator's default clock); not with --clock scaled or --speedup");
        }
        BeaconExchange exchange = new BeaconExchange(spec.link(), new SplittableRandom(spec.experiment().seed()));
        try (SimScheduler scheduler = virtual ? new VirtualTime()
                     : new WallScheduler(new ScaledClock(spec.experiment().speedup()), "sim-tasks", 2);
             // Bound before any vehicle boots, so a taken port fails at once; null for a protocol without radio.
             Broker broker = spec.protocol().usesRadio() && !virtual
                     ? Broker.start(spec.medium().brokerAddress(), exchange, scheduler.clock()) : null;
             CallbackGuard guard = new CallbackGuard(CALLBACK_LIMIT, !virtual);
             VehicleBackend backend = backends.create(spec, scheduler);
             MavController controller = new MavController(scheduler.clock(),
                     MavControllerConfig.defaults().withUdpBind(spec.vehicles().controllerUdp()))) {
            if (virtual) {
                controller.startVirtual(scheduler);
            } else {
                controller.start();
            }
            RadioMedium medium = !spec.protocol().usesRadio() ? null
                    : virtual ? new MemoryMedium(exchange, scheduler.clock()) : new BrokerMedium(broker);
            Utm utm = Utm.containing(spec.scenario().mission(1).start());
            Avoidance avoidance = new PluginAvoidance(spec.protocol(), medium, scheduler, utm, uploads(spec),
                    listener, guard);
            Experiment experiment = new Experiment(spec.scenario(), spec.experiment(), scheduler.clock(), scheduler,
                    backend, controller, avoidance, CollisionCheck.of(spec.medium()),
                    spec.medium().collisionCheckPeriod(), spec.collisions(), listener, control);
            RunResult result = experiment.run();
            writer.write(result, routes(spec), spec.outDir());
            Map<Integer, List<ProtocolStates.Change>> states = experiment.protocolStates();
            if (!states.isEmpty()) {
                ProtocolStates.write(states, spec.outDir()); // the replay colours drones by them
            }
            return result;
        }
    }

    private static Map<Integer, List<MissionItem>> uploads(RunSpec spec) {
        return uploads(spec.scenario(), spec.experiment().drones());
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
        EmulatorOptions emulator = EmulatorOptions.arduCopter357().withWind(spec.experiment().wind(),
                spec.experiment().seed()).withGpsNoise(spec.experiment().gpsNoiseM());
        return switch (spec.backend()) {
            case EmulatedBackend.NAME -> spec.experiment().virtual()
                    ? new VirtualEmulatedBackend(scheduler, emulator, MAVLINK_LATENCY,
                            spec.experiment().mavlinkFaults(), spec.experiment().seed())
                    : new EmulatedBackend(scheduler.clock(), emulator);
            case SitlBackend.NAME -> new SitlBackend(spec.sitlBinary(), spec.configDir().resolve(SITL_DEFAULTS), spec.outDir(),
                    spec.experiment().speedup(), spec.experiment().wind(), spec.vehicles().mavproxy());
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
}
