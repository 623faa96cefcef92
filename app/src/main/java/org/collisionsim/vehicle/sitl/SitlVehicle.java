package org.collisionsim.vehicle.sitl;

import java.io.IOException;
import java.lang.System.Logger.Level;
import java.math.BigDecimal;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.vehicle.MavEndpoint;
import org.collisionsim.vehicle.Vehicle;

/**
 * One drone as an ArduCopter SITL process: {@code arducopter -S -I n --home lat,lon,alt,yaw --model + --speedup S
 * --defaults <file> -w}, run in its own folder (SITL keeps eeprom.bin, logs/ and terrain/ in its working folder)
 * with its output in {@code sitl-<id>.log}. It serves MAVLink on TCP 5760+10n and waits for a client there
 * before it boots.
 */
public final class SitlVehicle implements Vehicle {

    private static final System.Logger LOG = System.getLogger(SitlVehicle.class.getName());
    private static final long POLL_MS = 20;

    private final int droneId;
    private final GeoPoint home;
    private final double headingDeg;
    private final InetSocketAddress controllerUdp;
    private final SitlSettings settings;
    private final SitlInstances instances;
    private final Consumer<SitlVehicle> onClosed;
    private final CompletableFuture<String> died = new CompletableFuture<>();

    private volatile boolean closing;
    private boolean closed;
    private SitlInstances.Reservation reservation;
    private Process process;
    private Process mavproxy;
    private MavEndpoint endpoint;

    SitlVehicle(int droneId, GeoPoint home, double headingDeg, InetSocketAddress controllerUdp, SitlSettings settings,
            SitlInstances instances, Consumer<SitlVehicle> onClosed) {
        if (droneId < 1 || droneId > SitlInstances.MAX_INSTANCE) {
            throw new IllegalArgumentException("SITL drone ids go from 1 to " + SitlInstances.MAX_INSTANCE
                    + " (8-bit MAVLink system id): " + droneId);
        }
        this.droneId = droneId;
        this.home = home;
        this.headingDeg = headingDeg;
        this.controllerUdp = controllerUdp;
        this.settings = settings;
        this.instances = instances;
        this.onClosed = onClosed;
    }

    @Override
    public int droneId() {
        return droneId;
    }

    /** This drone's SITL working folder. */
    public Path workDir() {
        return settings.workRoot().resolve("sitl-" + droneId);
    }

    /** Where the process's stdout and stderr go. */
    public Path logFile() {
        return settings.workRoot().resolve("sitl-" + droneId + ".log");
    }

    /** Starts the process and returns once it listens on its MAVLink port. */
    @Override
    public synchronized void start() throws IOException {
        if (closing || process != null) {
            throw new IllegalStateException("drone " + droneId + ": SITL already started or closed");
        }
        reservation = instances.reserve();
        int instance = reservation.instance();
        try {
            Files.createDirectories(workDir());
            Path parm = workDir().resolve("defaults.parm");
            Files.writeString(parm, settings.defaults().forDrone(droneId), StandardCharsets.UTF_8);
            process = new ProcessBuilder(command(instance, parm))
                    .directory(workDir().toFile())
                    .redirectErrorStream(true)
                    .redirectOutput(logFile().toFile())
                    .start();
        } catch (IOException e) {
            release();
            throw new IOException("drone " + droneId + ": cannot start SITL " + settings.binary() + ": "
                    + e.getMessage(), e);
        }
        process.onExit().thenAccept(p -> {
            if (!closing) {
                died.complete("SITL of drone " + droneId + " exited with code " + p.exitValue() + " (see "
                        + logFile() + ")");
            }
        });
        InetSocketAddress address = new InetSocketAddress("127.0.0.1", SitlInstances.mavlinkPort(instance));
        try {
            awaitListening(address);
            if (settings.mavproxy() != null) {
                startMavproxy(address);
            }
        } catch (IOException e) {
            stopProcess();
            release();
            throw e;
        }
        endpoint = settings.mavproxy() != null ? new MavEndpoint.Udp(MavEndpoint.Udp.ANY_SENDER)
                : new MavEndpoint.Tcp(address);
    }

    /** MAVProxy's telemetry log of this drone, with {@code --via mavproxy}. */
    public Path tlogFile() {
        return settings.workRoot().resolve("mavproxy-" + droneId + ".tlog");
    }

    /**
     * MAVProxy's modules that fetch the mission, fence, rally points and parameters at connection (wp, fence,
     * rally, param, ftp) are left out: their transfers would cross the controller's mission upload.
     */
    static final String QUIET_MAVPROXY_MODULES = "log,signing,relay,arm,mode,rc,misc,cmdlong,battery,output";

    /**
     * MAVProxy as SITL's client, forwarding by UDP to the controller as it does from a VM; it leaves the stream
     * rates to the controller. It sends from a port of its own: the controller finds it by the system id.
     */
    private void startMavproxy(InetSocketAddress sitl) throws IOException {
        List<String> command = List.of(settings.mavproxy().toString(),
                "--master", "tcp:" + sitl.getHostString() + ":" + sitl.getPort(),
                "--out", "udp:" + controllerUdp.getAddress().getHostAddress() + ":" + controllerUdp.getPort(),
                "--daemon", "--non-interactive", "--streamrate", "-1", "--logfile", tlogFile().toString(),
                "--default-modules", QUIET_MAVPROXY_MODULES);
        Path log = settings.workRoot().resolve("mavproxy-" + droneId + ".log");
        mavproxy = new ProcessBuilder(command).directory(workDir().toFile()).redirectErrorStream(true)
                .redirectOutput(log.toFile()).start();
        mavproxy.onExit().thenAccept(p -> {
            if (!closing) {
                died.complete("MAVProxy of drone " + droneId + " exited with code " + p.exitValue() + " (see " + log
                        + ")");
            }
        });
    }

    /** The command line for instance n (package-private so tests can check it without a process). */
    List<String> command(int instance, Path parm) {
        double yawDeg = ((headingDeg % 360) + 360) % 360;
        String homeArg = String.join(",", plain(home.latDeg()), plain(home.lonDeg()), plain(home.altM()),
                plain(yawDeg));
        List<String> command = new ArrayList<>();
        command.add(settings.binary().toString());
        // Synthetic clock: simulated time advances at the speedup rate, not with the wall clock.
        command.add("-S");
        command.add("-I");
        command.add(Integer.toString(instance));
        command.add("--home");
        command.add(homeArg);
        command.add("--model");
        command.add("+");
        // No FlightGear view packets, one per physics frame: a third of an idle SITL's CPU (docs/sitl.md)
        command.add("--disable-fgview");
        command.add("--speedup");
        command.add(plain(settings.speedup()));
        command.add("--defaults");
        command.add(parm.toAbsolutePath().toString());
        // Wipe eeprom.bin, else parameters saved by an earlier run in this folder would override the defaults.
        command.add("-w");
        return command;
    }

    /** Decimal without exponent (Double.toString would write 1.0E-5) and without trailing zeros. */
    private static String plain(double value) {
        return BigDecimal.valueOf(value).stripTrailingZeros().toPlainString();
    }

    /**
     * Polls by connecting. SITL 3.5 and 4.x both go back to waiting for a client when one disconnects, so the
     * probe does not disturb the boot.
     */
    private void awaitListening(InetSocketAddress address) throws IOException {
        long deadline = System.nanoTime() + settings.startTimeout().toNanos();
        while (true) {
            if (closing) {
                throw new IOException("drone " + droneId + ": closed while SITL was starting");
            }
            if (!process.isAlive()) {
                throw new IOException("drone " + droneId + ": SITL exited with code " + process.exitValue()
                        + " before listening on " + address.getPort() + " (see " + logFile() + ")");
            }
            try (Socket socket = new Socket()) {
                socket.connect(address, (int) POLL_MS * 10);
                return;
            } catch (IOException notYet) {
                if (System.nanoTime() > deadline) {
                    throw new IOException("drone " + droneId + ": SITL did not listen on TCP " + address.getPort()
                            + " within " + settings.startTimeout().toSeconds() + " s (see " + logFile() + ")");
                }
            }
            try {
                process.waitFor(POLL_MS, TimeUnit.MILLISECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IOException("drone " + droneId + ": interrupted while SITL was starting", e);
            }
        }
    }

    @Override
    public synchronized MavEndpoint endpoint() {
        if (endpoint == null) {
            throw new IllegalStateException("drone " + droneId + ": SITL not started");
        }
        return endpoint;
    }

    @Override
    public CompletableFuture<String> died() {
        return died;
    }

    /** Process id while running, for diagnostics and tests. */
    synchronized ProcessHandle processHandle() {
        if (process == null) {
            throw new IllegalStateException("drone " + droneId + ": SITL not started");
        }
        return process.toHandle();
    }

    @Override
    public void close() {
        closing = true;
        synchronized (this) {
            if (closed) {
                return;
            }
            closed = true;
            stopProcess();
            release();
        }
        onClosed.accept(this);
    }

    private void stopProcess() {
        // MAVProxy first: it would report SITL's end as a lost link.
        if (mavproxy != null && !ProcessTree.stop(mavproxy, settings.stopGrace())) {
            LOG.log(Level.WARNING, "drone {0}: MAVProxy process {1} did not stop", droneId, mavproxy.pid());
        }
        if (process != null && !ProcessTree.stop(process, settings.stopGrace())) {
            LOG.log(Level.WARNING, "drone {0}: SITL process {1} did not stop", droneId, process.pid());
        }
    }

    private void release() {
        if (reservation != null) {
            reservation.close();
            reservation = null;
        }
    }
}
