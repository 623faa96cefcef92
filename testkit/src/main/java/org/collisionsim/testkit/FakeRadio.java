package org.collisionsim.testkit;

import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import org.collisionsim.api.Datagram;
import org.collisionsim.api.Radio;

/**
 * A drone's radio in a test: what it sent is kept, what it receives is what the test (or a {@link Swarm}) delivers.
 * Like the engine's, it refuses payloads over {@link #MAX_PAYLOAD_BYTES} and sends nothing while off (before the
 * drone has a position, after the test).
 */
public final class FakeRadio implements Radio {

    private final List<ByteBuffer> sent = new ArrayList<>();
    private final List<Datagram> inbox = new ArrayList<>();
    private final Consumer<ByteBuffer> air;
    private boolean on = true;

    /** A radio whose broadcasts go nowhere but {@link #sent()}. */
    public FakeRadio() {
        this(b -> { });
    }

    /** A radio whose broadcasts also go to {@code air} (a copy, read-only). */
    public FakeRadio(Consumer<ByteBuffer> air) {
        this.air = air;
    }

    @Override
    public boolean send(ByteBuffer payload) {
        if (payload.remaining() > MAX_PAYLOAD_BYTES) {
            throw new IllegalArgumentException("payload of " + payload.remaining() + " bytes, above "
                    + MAX_PAYLOAD_BYTES);
        }
        if (!on) {
            return false;
        }
        ByteBuffer copy = ByteBuffer.allocate(payload.remaining()).put(payload.duplicate()).flip().asReadOnlyBuffer();
        sent.add(copy);
        air.accept(copy);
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
}
