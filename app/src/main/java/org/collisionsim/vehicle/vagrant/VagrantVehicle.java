package org.collisionsim.vehicle.vagrant;

import java.io.IOException;
import java.io.InterruptedIOException;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.vehicle.MavEndpoint;
import org.collisionsim.vehicle.Vehicle;

/**
 * One drone in a Vagrant VM. Its VM is booted by the backend's worker for that drone (status, halt, up,
 * ssh-config); {@link #start()} waits for it, logs in over SSH and starts the VM command, which sends MAVLink by
 * UDP to the controller. The SSH session ending before {@link #close()} is the drone dying.
 */
public final class VagrantVehicle implements Vehicle {

    private final int droneId;
    private final GeoPoint home;
    private final double headingDeg;
    private final InetSocketAddress controllerUdp;
    private final CompletableFuture<SshTarget> booted;
    private final VagrantBackend.Shared shared;
    private final Consumer<VagrantVehicle> onClosed;
    private final CompletableFuture<String> died = new CompletableFuture<>();

    private volatile boolean closing;
    private VmShell.Running running;
    private OutputStream log;

    VagrantVehicle(int droneId, GeoPoint home, double headingDeg, InetSocketAddress controllerUdp,
                   CompletableFuture<SshTarget> booted, VagrantBackend.Shared shared,
                   Consumer<VagrantVehicle> onClosed) {
        this.droneId = droneId;
        this.home = home;
        this.headingDeg = headingDeg;
        this.controllerUdp = controllerUdp;
        this.booted = booted;
        this.shared = shared;
        this.onClosed = onClosed;
    }

    @Override
    public int droneId() {
        return droneId;
    }

    /** The VM command's output (through its terminal). */
    public Path logFile() {
        return shared.outDir().resolve("vm-" + droneId + ".log");
    }

    @Override
    public void start() throws IOException {
        SshTarget target = awaitBoot();
        String command = shared.command().expand(droneId, home, headingDeg, controllerUdp, shared.speedup());
        synchronized (this) {
            if (closing) {
                throw new IOException("drone " + droneId + ": closed while its VM was starting");
            }
            Files.createDirectories(shared.outDir());
            log = Files.newOutputStream(logFile());
            log.write(("$ " + command + "\n").getBytes(java.nio.charset.StandardCharsets.UTF_8));
            try {
                running = shared.shell().start(target, command, log, shared.timeouts().ssh());
            } catch (IOException e) {
                closeLog();
                throw new IOException("VM " + shared.folder(droneId) + ": " + e.getMessage(), e);
            }
            watch(running);
        }
    }

    private void watch(VmShell.Running session) {
        session.channel().addCloseFutureListener(f -> {
            if (!closing) {
                Integer exit = session.channel().getExitStatus();
                died.complete("the command in VM " + shared.folder(droneId) + " ended"
                        + (exit != null ? " with exit status " + exit : " (SSH session closed)") + "; see "
                        + logFile());
            }
        });
    }

    private SshTarget awaitBoot() throws IOException {
        try {
            return booted.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new InterruptedIOException("drone " + droneId + ": interrupted while its VM was booting");
        } catch (ExecutionException e) {
            Throwable cause = e.getCause() instanceof java.io.UncheckedIOException u ? u.getCause() : e.getCause();
            throw cause instanceof IOException io ? new IOException(io.getMessage(), io)
                    : new IOException("VM " + shared.folder(droneId) + ": " + cause, cause);
        }
    }

    /** The VM sends from an address and port of its own choosing; its system id (the drone id) tells it apart. */
    @Override
    public MavEndpoint endpoint() {
        return new MavEndpoint.Udp(MavEndpoint.Udp.ANY_SENDER);
    }

    @Override
    public CompletableFuture<String> died() {
        return died;
    }

    /** Ends the SSH session (and with it the VM's processes); the backend halts the VM. */
    @Override
    public void close() {
        closing = true;
        synchronized (this) {
            if (running != null) {
                running.close();
                running = null;
            }
            closeLog();
        }
        onClosed.accept(this);
    }

    private void closeLog() {
        if (log != null) {
            try {
                log.close();
            } catch (IOException e) {
                System.err.println("warning: " + logFile() + " not closed cleanly: " + e.getMessage());
            }
            log = null;
        }
    }
}
