package org.collisionsim.api;

import java.nio.ByteBuffer;
import java.util.List;

/**
 * The drone's wireless interface: broadcasts (and datagrams to one drone) reach the other drones that the run's link model lets hear them
 * (range, 802.11a losses on the 3D distance), as the thesis' beacons do. No acknowledgement, no retry, no order
 * between senders: a radio, not a network.
 */
public interface Radio {

    /** The largest payload of one datagram (a full thesis beacon of 120 points). */
    int MAX_PAYLOAD_BYTES = 1468;

    /**
     * Broadcasts the bytes from {@code payload}'s position to its limit (left as they were).
     *
     * @return whether it went on the air (not after the test, nor before the drone has a position)
     * @throws IllegalArgumentException above {@link #MAX_PAYLOAD_BYTES}
     */
    boolean send(ByteBuffer payload);

    /**
     * Sends the bytes to drone {@code droneId} alone: on the air as a broadcast is (no acknowledgement, no retry),
     * its reception judged by the link model as a broadcast's, and kept by that drone only.
     *
     * @return whether it went on the air, as for {@link #send}
     * @throws IllegalArgumentException above {@link #MAX_PAYLOAD_BYTES}, or for an id that is not another drone of
     *                                  the run
     * @since 1.1.0
     */
    boolean sendTo(int droneId, ByteBuffer payload);

    /** Every datagram received since the previous call, oldest first; never blocks. */
    List<Datagram> receive();
}
