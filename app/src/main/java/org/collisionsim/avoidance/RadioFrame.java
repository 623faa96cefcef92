package org.collisionsim.avoidance;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.Optional;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.api.Radio;

/**
 * What a drone's radio puts on the in-memory medium: who sends, where it is (the medium needs it for the link
 * model; the protocol's bytes need not carry it) and the protocol's payload, big-endian:
 * {@code sender short | positioned byte | 0 byte | x, y, z float (UTM, relative altitude) | destination short |
 * payload}, the destination 0 for a broadcast.
 *
 * @param x       UTM easting; meaningless when not positioned
 * @param payload the protocol's bytes (a copy of its own, shared by every receiver)
 */
public record RadioFrame(short senderId, boolean positioned, float x, float y, float z, short destinationId,
                         byte[] payload) {

    /** The destination of a broadcast. */
    public static final short BROADCAST = 0;
    public static final int HEADER_BYTES = 18;
    public static final int MAX_BYTES = HEADER_BYTES + Radio.MAX_PAYLOAD_BYTES;

    /** Clears {@code out}, writes the header of a frame and the bytes of {@code payload} (left as they were). */
    public static void encode(short senderId, boolean positioned, float x, float y, float z, short destinationId,
                              ByteBuffer payload, ByteBuffer out) {
        out.clear().order(ByteOrder.BIG_ENDIAN);
        out.putShort(senderId).put((byte) (positioned ? 1 : 0)).put((byte) 0).putFloat(x).putFloat(y).putFloat(z)
                .putShort(destinationId).put(payload.duplicate());
        out.flip();
    }

    /** A payload larger than a datagram is a plug-in's bug, refused before anything goes on the air. */
    public static void requireFits(ByteBuffer payload) {
        if (payload.remaining() > Radio.MAX_PAYLOAD_BYTES) {
            throw new IllegalArgumentException("a datagram holds at most " + Radio.MAX_PAYLOAD_BYTES + " bytes, got "
                    + payload.remaining());
        }
    }

    /** As above, stamped with where the sender is now ({@code position} null: no fix yet, not positioned). */
    public static void encode(short senderId, UtmPoint position, short destinationId, ByteBuffer payload,
                              ByteBuffer out) {
        if (position == null) {
            encode(senderId, false, 0, 0, 0, destinationId, payload, out);
        } else {
            encode(senderId, true, (float) position.eastingM(), (float) position.northingM(), (float) position.altM(),
                    destinationId, payload, out);
        }
    }

    /** The frame in {@code in}, or empty when shorter than a header, too long, or with unknown flags. */
    public static Optional<RadioFrame> decode(ByteBuffer in) {
        ByteBuffer b = in.slice().order(ByteOrder.BIG_ENDIAN);
        if (b.remaining() < HEADER_BYTES || b.remaining() > MAX_BYTES) {
            return Optional.empty();
        }
        short sender = b.getShort();
        byte flags = b.get();
        byte zero = b.get();
        if ((flags & ~1) != 0 || zero != 0) {
            return Optional.empty();
        }
        float x = b.getFloat();
        float y = b.getFloat();
        float z = b.getFloat();
        short destination = b.getShort();
        byte[] payload = new byte[b.remaining()];
        b.get(payload);
        return Optional.of(new RadioFrame(sender, flags == 1, x, y, z, destination, payload));
    }
}
