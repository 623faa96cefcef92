package org.collisionsim.api;

import java.nio.ByteBuffer;

/**
 * One datagram a drone's radio received.
 *
 * @param senderId      the drone that sent it
 * @param receivedNanos simulation time it arrived (on the loopback medium it stands for the send time)
 * @param payload       the bytes sent, read-only
 */
public record Datagram(int senderId, long receivedNanos, ByteBuffer payload) {

    public Datagram {
        payload = payload.asReadOnlyBuffer();
    }
}
