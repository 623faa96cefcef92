package org.collisionsim.vehicle;

import java.io.IOException;
import java.util.concurrent.CompletableFuture;

/**
 * One virtual drone's flight controller (built-in emulator, SITL process or Vagrant VM): starts it, gives its
 * MAVLink endpoint, reports that it died, stops it.
 */
public interface Vehicle extends AutoCloseable {

    int droneId();

    /** Boots the vehicle. Returns once its MAVLink endpoint is known; it may still be warming up (GPS). */
    void start() throws IOException;

    /** Valid after {@link #start()}. */
    MavEndpoint endpoint();

    /** Completes, with a reason, if the vehicle dies before {@link #close()}. Never completes otherwise. */
    CompletableFuture<String> died();

    /** Stops the vehicle and frees what it holds; idempotent. Failures are reported, not thrown. */
    @Override
    void close();
}
