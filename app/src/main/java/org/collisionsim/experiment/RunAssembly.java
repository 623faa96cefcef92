package org.collisionsim.experiment;

import java.io.IOException;
import java.time.Duration;
import java.util.HashMap;
import java.util.Map;
import java.util.SplittableRandom;
import org.collisionsim.avoidance.BeaconExchange;
import org.collisionsim.clock.EventLoop;
import org.collisionsim.geo.Utm;
import org.collisionsim.mavlink.MavController;
import org.collisionsim.mavlink.MavControllerConfig;
import org.collisionsim.api.InputException;
import org.collisionsim.vehicle.VehicleBackend;
import org.collisionsim.vehicle.emulator.EmulatedBackend;
import org.collisionsim.vehicle.sitl.SitlBackend;

/**
 * One run put together, the same way for every clock and every backend: its {@link EventLoop} (virtual, or paced
 * to wall time × speed-up), its vehicles, the MAVLink controller (its sockets opened only for vehicles outside the
 * JVM), the in-memory radio medium, the protocol plug-in and its watchdog, and the {@link Experiment} that flies
 * them. Closing it closes them all, in the reverse order.
 */
final class RunAssembly implements AutoCloseable {

    /** A MAVLink frame's trip each way between the emulator and the controller, as over loopback UDP. */
    static final Duration MAVLINK_LATENCY = Duration.ofMillis(1);

    private final EventLoop loop;
    private final CallbackWatchdog watchdog;
    private final VehicleBackend backend;
    private final MavController controller;
    private final Experiment experiment;

    RunAssembly(RunSpec spec, Runner.Backends backends, ExperimentListener listener, RunControl control)
            throws InputException, IOException {
        boolean virtual = spec.experiment().virtual();
        loop = virtual ? EventLoop.virtual() : EventLoop.paced(spec.experiment().speedup());
        watchdog = new CallbackWatchdog();
        VehicleBackend vehicles = null;
        MavController mav = null;
        try {
            vehicles = backends.create(spec, loop);
            // warnings until the experiment exists (sockets that fail to open) end the run at once
            mav = new MavController(loop, MavControllerConfig.defaults().withUdpBind(spec.vehicles().controllerUdp()),
                    this::warn);
            if (!EmulatedBackend.NAME.equals(spec.backend())) {
                mav.openSockets(); // the vehicles are outside the JVM
            }
            mav.start();
        } catch (InputException | IOException | RuntimeException e) {
            close(mav, vehicles);
            throw e;
        }
        backend = vehicles;
        controller = mav;
        BeaconExchange exchange = new BeaconExchange(spec.link(), new SplittableRandom(spec.experiment().seed()));
        RadioMedium medium = spec.protocol().usesRadio() ? new MemoryMedium(exchange, loop,
                spec.experiment().drones()) : null;
        Utm utm = Utm.containing(spec.scenario().mission(1).start());
        Avoidance avoidance = new PluginAvoidance(spec.protocol(), medium, loop, utm,
                Runner.uploads(spec.scenario(), spec.experiment().drones()), pluginRun(spec), listener, watchdog);
        experiment = new Experiment(spec.scenario(), spec.experiment(), loop, backend, controller, avoidance,
                spec.medium(), spec.collisions(), listener, control);
        spec.warnings().forEach(experiment::warn);
    }

    private static PluginRun pluginRun(RunSpec spec) {
        Map<Integer, Double> speeds = new HashMap<>();
        for (int id = 1; id <= spec.experiment().drones(); id++) {
            speeds.put(id, spec.scenario().speedMps(id));
        }
        return new PluginRun(spec.experiment().drones(), speeds, spec.experiment().seed(), spec.outDir());
    }

    /** What a spec asks that no run can give, refused before anything starts. */
    static void check(RunSpec spec) throws InputException {
        if (SitlBackend.NAME.equals(spec.backend()) && spec.experiment().drones() > SitlBackend.MAX_DRONES) {
            throw new InputException("--drones: SITL flies at most " + SitlBackend.MAX_DRONES
                    + " drones (8-bit MAVLink system ids), the scenario has " + spec.experiment().drones());
        }
        boolean emulated = EmulatedBackend.NAME.equals(spec.backend());
        if (spec.experiment().gpsNoiseM() > 0 && !emulated) {
            // SITL 3.5.7's SIM_GPS_NOISE is a slow sine on the altitude only (docs/batteries.md)
            throw new InputException("--gps-noise: the built-in emulator's; a " + spec.backend()
                    + " vehicle's GPS is its own (SITL 3.5.7 has no horizontal GPS noise)");
        }
        if (spec.experiment().virtual() && !emulated) {
            throw new InputException("--clock virtual: only the built-in emulator runs on virtual time; "
                    + spec.backend() + " vehicles keep their own time (use --clock scaled)");
        }
        if (!emulated && !spec.experiment().mavlinkFaults().none()) {
            throw new InputException("--mavlink-fault: faults are injected on the built-in emulator's in-memory "
                    + "links; a " + spec.backend() + " vehicle is reached over real sockets");
        }
    }

    EventLoop loop() {
        return loop;
    }

    CallbackWatchdog watchdog() {
        return watchdog;
    }

    MavController controller() {
        return controller;
    }

    Experiment experiment() {
        return experiment;
    }

    private void warn(String text) {
        if (experiment != null) {
            experiment.warn(text);
        } else {
            throw new IllegalStateException(text);
        }
    }

    @Override
    public void close() {
        close(controller, backend);
        watchdog.close();
        loop.close();
    }

    private static void close(MavController controller, VehicleBackend backend) {
        if (controller != null) {
            controller.close();
        }
        if (backend != null) {
            backend.close();
        }
    }
}
