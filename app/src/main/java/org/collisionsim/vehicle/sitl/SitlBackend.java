package org.collisionsim.vehicle.sitl;

import java.net.InetSocketAddress;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.InputException;
import org.collisionsim.vehicle.Executables;
import org.collisionsim.vehicle.Vehicle;
import org.collisionsim.vehicle.VehicleBackend;
import org.collisionsim.vehicle.Wind;

/**
 * Vehicles as ArduCopter SITL processes, one per drone. Whatever happens, no process outlives the run: each
 * vehicle's {@link Vehicle#close()} ends its process tree, {@link #close()} ends those still open (a run that
 * failed half-way), and a JVM shutdown hook does the same on Ctrl-C.
 */
public final class SitlBackend implements VehicleBackend {

    private static final Duration START_TIMEOUT = Duration.ofSeconds(15);
    private static final Duration STOP_GRACE = Duration.ofSeconds(3);

    private final SitlSettings settings;
    private final SitlInstances instances;
    private final Set<SitlVehicle> open = ConcurrentHashMap.newKeySet();
    private final Thread shutdownHook = new Thread(this::closeOpenVehicles, "sitl-shutdown");

    /**
     * @param binary       the arducopter executable (see {@link SitlBinary#resolve})
     * @param defaultsParm parameter defaults, e.g. config/sitl-defaults.param
     * @param workRoot     the run's output folder
     * @param speedup      simulation speed-up, &gt; 0 (1 = real time)
     * @throws InputException if the binary is not an executable file, the defaults file is unusable or the
     *                        speed-up is not positive
     */
    public SitlBackend(Path binary, Path defaultsParm, Path workRoot, double speedup) throws InputException {
        this(binary, defaultsParm, workRoot, speedup, Wind.CALM, null);
    }

    /**
     * As above, in a wind (SITL's SIM_WIND_* parameters, added to the defaults), and with a MAVProxy between each
     * SITL and the controller ({@code --via mavproxy}).
     *
     * @param mavproxy the mavproxy.py executable (a name on the PATH or a path), or null for none
     */
    public SitlBackend(Path binary, Path defaultsParm, Path workRoot, double speedup, Wind wind, String mavproxy)
            throws InputException {
        this(settings(binary, defaultsParm, workRoot, speedup, START_TIMEOUT, STOP_GRACE).withWind(wind)
                .withMavproxy(mavproxy == null ? null : Executables.find(mavproxy, "--mavproxy-bin",
                        System.getenv("PATH"), "pip install MAVProxy, or name it with --mavproxy-bin")),
                SitlInstances.machineWide());
    }

    SitlBackend(SitlSettings settings, SitlInstances instances) {
        this.settings = settings;
        this.instances = instances;
        Runtime.getRuntime().addShutdownHook(shutdownHook);
    }

    static SitlSettings settings(Path binary, Path defaultsParm, Path workRoot, double speedup,
            Duration startTimeout, Duration stopGrace) throws InputException {
        if (!(speedup > 0) || Double.isInfinite(speedup)) {
            throw new InputException("the SITL speed-up must be a positive number: " + speedup);
        }
        return new SitlSettings(SitlBinary.check(binary), SitlDefaults.load(defaultsParm),
                workRoot.toAbsolutePath(), speedup, startTimeout, stopGrace, null);
    }

    @Override
    public String name() {
        return NAME;
    }

    /** A SITL process runs at whatever speed its CPU allows, on its own clock. */
    @Override
    public boolean ownClock() {
        return true;
    }

    public static final String NAME = "sitl";

    /** Drone ids are 1..255: the MAVLink system id is set to the drone id. */
    public static final int MAX_DRONES = 255;

    /** A SITL vehicle; drone ids are 1..{@link #MAX_DRONES} (the MAVLink system id is set to the drone id). */
    @Override
    public SitlVehicle create(int droneId, GeoPoint home, double headingDeg, InetSocketAddress controllerUdp) {
        SitlVehicle vehicle = new SitlVehicle(droneId, home, headingDeg, controllerUdp, settings, instances,
                open::remove);
        open.add(vehicle);
        return vehicle;
    }

    /** Ends the processes of vehicles their owner has not closed, and drops the shutdown hook. */
    @Override
    public void close() {
        closeOpenVehicles();
        try {
            Runtime.getRuntime().removeShutdownHook(shutdownHook);
        } catch (IllegalStateException alreadyShuttingDown) {
            // The hook is running or about to: it does the same work.
        }
    }

    private void closeOpenVehicles() {
        // Closed in parallel so that n stubborn processes cost one grace period, not n.
        List<SitlVehicle> toClose = List.copyOf(open);
        toClose.parallelStream().forEach(SitlVehicle::close);
    }
}
