package org.collisionsim.protocol.dtn;

import java.nio.ByteBuffer;
import java.util.Optional;
import org.collisionsim.api.Radio;

/**
 * One drone's part in spreading a message, pure: what to send at each turn, what to make of what arrived.
 * Wire format, big-endian: a hello is {@code 'H' | holds byte}; the message is
 * {@code 'M' | source short | createdNanos long | hops byte | body}.
 */
final class Dissemination {

    static final int MESSAGE_HEADER_BYTES = 12;
    static final int MAX_MESSAGE_BYTES = Radio.MAX_PAYLOAD_BYTES - MESSAGE_HEADER_BYTES;
    private static final byte HELLO = 'H';
    private static final byte MESSAGE = 'M';

    private final int droneId;
    private final int sourceId;
    private final int bodyBytes;
    /** When the message was made (simulation nanos), or -1 while this drone has not got it. */
    private long createdNanos = -1;
    private long receivedNanos = -1;
    private int hops = -1;
    private int fromId = -1;
    /** A drone without the message was heard since this drone's previous turn. */
    private boolean someoneLacksIt;
    private long copiesHeard;
    private long sent;

    Dissemination(int droneId, int sourceId, int bodyBytes) {
        this.droneId = droneId;
        this.sourceId = sourceId;
        this.bodyBytes = bodyBytes;
    }

    /** The test started: the source makes the message. */
    void testStarted(long nowNanos) {
        if (droneId == sourceId) {
            createdNanos = nowNanos;
            receivedNanos = nowNanos;
            hops = 0;
        }
    }

    boolean holds() {
        return receivedNanos >= 0;
    }

    /** Files one datagram; true when it brought this drone the message for the first time. */
    boolean receive(int senderId, long atNanos, ByteBuffer payload) {
        if (payload.remaining() < 2) {
            return false;
        }
        ByteBuffer b = payload.duplicate();
        byte kind = b.get();
        if (kind == HELLO) {
            someoneLacksIt |= b.get() == 0;
            return false;
        }
        if (kind != MESSAGE || b.remaining() < MESSAGE_HEADER_BYTES - 1) {
            return false;
        }
        b.getShort(); // the source: one message in a run
        long created = b.getLong();
        int hopsSoFar = b.get() & 0xff;
        if (holds()) {
            copiesHeard++;
            return false;
        }
        createdNanos = created;
        receivedNanos = atNanos;
        hops = hopsSoFar + 1;
        fromId = senderId;
        return true;
    }

    /** What to broadcast at this turn: always the hello, and the message when someone lacks it. */
    ByteBuffer[] turn() {
        ByteBuffer hello = ByteBuffer.allocate(2).put(HELLO).put((byte) (holds() ? 1 : 0)).flip();
        if (!holds() || !someoneLacksIt) {
            return new ByteBuffer[] {hello};
        }
        someoneLacksIt = false;
        ByteBuffer message = ByteBuffer.allocate(MESSAGE_HEADER_BYTES + bodyBytes).put(MESSAGE)
                .putShort((short) sourceId).putLong(createdNanos).put((byte) Math.min(255, hops));
        message.position(message.limit());
        return new ByteBuffer[] {hello, message.flip()};
    }

    void countSent() {
        sent++;
    }

    /** Seconds from the message's making to its arrival here, if it arrived. */
    Optional<Double> delayS() {
        return holds() ? Optional.of((receivedNanos - createdNanos) / 1e9) : Optional.empty();
    }

    int hops() {
        return hops;
    }

    int fromId() {
        return fromId;
    }

    long copiesHeard() {
        return copiesHeard;
    }

    long sent() {
        return sent;
    }

    long receivedNanos() {
        return receivedNanos;
    }
}
