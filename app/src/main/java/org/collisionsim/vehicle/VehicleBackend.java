package org.collisionsim.vehicle;

import java.net.InetSocketAddress;
import org.collisionsim.api.GeoPoint;

/** Makes vehicles of one kind (emulated, sitl, vagrant) and owns what they share. */
public interface VehicleBackend extends AutoCloseable {

    /** The name used on the command line and in the results. */
    String name();

    /**
     * A new, not yet started vehicle.
     *
     * @param droneId       1-based
     * @param home          start position (altitude: ground, metres above sea level)
     * @param headingDeg    initial heading
     * @param controllerUdp where a UDP vehicle sends its MAVLink (ignored by TCP vehicles)
     */
    Vehicle create(int droneId, GeoPoint home, double headingDeg, InetSocketAddress controllerUdp);

    /**
     * Whether the vehicles keep their own time, which the simulation clock only approximates (SITL processes
     * may lag behind the speed-up): the run's times are then read from the vehicles' boot time.
     */
    default boolean ownClock() {
        return false;
    }

    /** Stops whatever the backend itself runs (shared threads, sockets); vehicles are closed by their owner. */
    @Override
    void close();
}
