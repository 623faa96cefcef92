package org.collisionsim.vehicle.emulator;

import java.net.InetSocketAddress;
import java.util.concurrent.CompletableFuture;
import org.collisionsim.mavlink.DroneState;

/** One copter served by an {@link EmulatorHost} behind its own socket. Thread-safe. */
public interface HostedCopter extends AutoCloseable {

    /** UDP: the address the copter sends from and listens on. TCP: the address it listens on. */
    InetSocketAddress localAddress();

    /** Completes with a reason if the copter's socket fails; never completes after a normal {@link #close()}. */
    CompletableFuture<String> died();

    /** The copter's state as of the last physics tick. */
    DroneState state();

    /** Frames received from the controller that were dropped (bad checksum, unknown message, garbage). */
    long badFrames();

    /** Stops the copter and closes its socket; idempotent. */
    @Override
    void close();
}
