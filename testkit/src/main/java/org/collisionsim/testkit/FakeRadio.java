package org.collisionsim.testkit;

import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.List;
import org.collisionsim.api.Datagram;
import org.collisionsim.api.Radio;

/**
 * A drone's radio in a test: what it sent is kept, what it receives is what the test (or a {@link Swarm}) delivers.
 * Like the engine's, it refuses payloads over {@link #MAX_PAYLOAD_BYTES} and sends nothing while off (before the
 * drone has a position, after the test).
 */
public final class FakeRadio implements Radio {

    /** Where a datagram goes: {@link #EVERYONE}, or one drone's id. */
    public interface Air {
        void carry(int destinationId, ByteBuffer payload);
    }

    /** The destination of a broadcast. */
    public static final int EVERYONE = 0;

    private final List<ByteBuffer> sent = new ArrayList<>();
    private final List<Integer> destinations = new ArrayList<>();
    private final List<Datagram> inbox = new ArrayList<>();
    private final Air air;
    private boolean on = true;

    /** A radio whose datagrams go nowhere but {@link #sent()}. */
    public FakeRadio() {
        this((to, b) -> { });
    }

    /** A radio whose datagrams also go to {@code air} (a copy, read-only). */
    public FakeRadio(Air air) {
        this.air = air;
    }

    @Override
    public boolean send(ByteBuffer payload) {
        return put(EVERYONE, payload);
    }

    /** As the engine's: any id but 0 is taken (a {@link Swarm} refuses one that is not another drone's). */
    @Override
    public boolean sendTo(int droneId, ByteBuffer payload) {
        if (droneId == EVERYONE) {
            throw new IllegalArgumentException("no drone has id 0");
        }
        return put(droneId, payload);
    }

    private boolean put(int destinationId, ByteBuffer payload) {
        if (payload.remaining() > MAX_PAYLOAD_BYTES) {
            throw new IllegalArgumentException("payload of " + payload.remaining() + " bytes, above "
                    + MAX_PAYLOAD_BYTES);
        }
        if (!on) {
            return false;
        }
        ByteBuffer copy = ByteBuffer.allocate(payload.remaining()).put(payload.duplicate()).flip().asReadOnlyBuffer();
        sent.add(copy);
        destinations.add(destinationId);
        air.carry(destinationId, copy);
        return true;
    }

    @Override
    public List<Datagram> receive() {
        List<Datagram> out = List.copyOf(inbox);
        inbox.clear();
        return out;
    }

    /** Hands a datagram to the drone: its next {@link #receive()} returns it. */
    public void deliver(Datagram d) {
        inbox.add(d);
    }

    /** Whether broadcasts go on the air (a radio that is off sends nothing and says so). */
    public void setOn(boolean on) {
        this.on = on;
    }

    /** Every payload that went on the air, oldest first. */
    public List<ByteBuffer> sent() {
        return List.copyOf(sent);
    }

    /** Where each of {@link #sent()} went: {@link #EVERYONE}, or a drone's id. */
    public List<Integer> destinations() {
        return List.copyOf(destinations);
    }
}
