package org.collisionsim.protocol.dtn;

import java.nio.BufferUnderflowException;
import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.List;
import org.collisionsim.api.Radio;

/**
 * The DTN routers' datagrams, big-endian, each starting with its kind:
 *
 * <ul>
 *   <li>hello (broadcast): {@code 'h' | digest long | entries int}, the digest and length of the sender's summary
 *       vector (13 bytes);</li>
 *   <li>summary request (to one drone): {@code 'q'} — "send me your summary vector";</li>
 *   <li>summary part (to one drone): {@code 's' | digest long | part byte | parts byte | n short | n × (source short,
 *       seq int with its top bit set for an id known delivered)}: the vector in at most 255 parts of at most
 *       {@link #ENTRIES_PER_PART} ids (6 bytes an id), so that a part fits in one datagram;</li>
 *   <li>message (to one drone): {@code 'm' | source short | seq int | destination short | created long (simulation
 *       nanos) | lifetime int (ms) | hops byte | copies short | body}, a 24-byte header, and so a body of at most
 *       {@link #MAX_BODY_BYTES}: a message is never split.</li>
 * </ul>
 */
final class Wire {

    static final byte HELLO = 'h';
    static final byte SUMMARY_REQUEST = 'q';
    static final byte SUMMARY = 's';
    static final byte MESSAGE = 'm';

    static final int HELLO_BYTES = 13;
    static final int SUMMARY_HEADER_BYTES = 13;
    static final int ENTRY_BYTES = 6;
    static final int ENTRIES_PER_PART = (Radio.MAX_PAYLOAD_BYTES - SUMMARY_HEADER_BYTES) / ENTRY_BYTES;
    static final int MAX_PARTS = 255;
    static final int MESSAGE_HEADER_BYTES = 24;
    static final int MAX_BODY_BYTES = Radio.MAX_PAYLOAD_BYTES - MESSAGE_HEADER_BYTES;
    private static final int DELIVERED_BIT = 0x8000_0000;

    /** A datagram read back. */
    sealed interface Frame permits Hello, SummaryRequest, SummaryPart, Data {
    }

    record Hello(long digest, int entries) implements Frame {
    }

    record SummaryRequest() implements Frame {
    }

    /** One part of a summary vector: its entries as {@link MessageStore#entry} makes them. */
    record SummaryPart(long digest, int part, int parts, long[] entries) implements Frame {
    }

    record Data(Message message, int copies) implements Frame {
    }

    private Wire() {
    }

    static ByteBuffer hello(long digest, int entries) {
        return ByteBuffer.allocate(HELLO_BYTES).put(HELLO).putLong(digest).putInt(entries).flip();
    }

    static ByteBuffer summaryRequest() {
        return ByteBuffer.allocate(1).put(SUMMARY_REQUEST).flip();
    }

    /**
     * The summary vector {@code entries} (whose digest is {@code digest}) in parts; past
     * {@code MAX_PARTS × ENTRIES_PER_PART} ids the rest is left out (the receiver then sees a digest that does not
     * match and asks again: a buffer that large does not fit this protocol).
     */
    static List<ByteBuffer> summary(long digest, long[] entries) {
        int parts = Math.max(1, Math.min(MAX_PARTS, (entries.length + ENTRIES_PER_PART - 1) / ENTRIES_PER_PART));
        List<ByteBuffer> out = new ArrayList<>(parts);
        for (int p = 0; p < parts; p++) {
            int from = p * ENTRIES_PER_PART;
            int n = Math.max(0, Math.min(ENTRIES_PER_PART, entries.length - from));
            ByteBuffer b = ByteBuffer.allocate(SUMMARY_HEADER_BYTES + n * ENTRY_BYTES).put(SUMMARY).putLong(digest)
                    .put((byte) p).put((byte) parts).putShort((short) n);
            for (int i = from; i < from + n; i++) {
                long key = entries[i] >>> 1;
                int seq = (int) key | ((entries[i] & 1) != 0 ? DELIVERED_BIT : 0);
                b.putShort((short) (key >>> 32)).putInt(seq);
            }
            out.add(b.flip());
        }
        return out;
    }

    static ByteBuffer data(Message m, int copies) {
        ByteBuffer b = ByteBuffer.allocate(MESSAGE_HEADER_BYTES + m.bodyBytes()).put(MESSAGE)
                .putShort((short) m.id().source()).putInt(m.id().seq()).putShort((short) m.destination())
                .putLong(m.createdNanos()).putInt((int) (m.lifetimeNanos() / 1_000_000)).put((byte) m.hops())
                .putShort((short) copies);
        b.position(b.limit()); // the body: zeros, only its size matters to the link
        return b.flip();
    }

    /** The frame in {@code payload}, or null when it is none of these (too short, unknown kind, bad values). */
    static Frame read(ByteBuffer payload) {
        ByteBuffer b = payload.duplicate();
        try {
            if (!b.hasRemaining()) {
                return null;
            }
            byte kind = b.get();
            switch (kind) {
                case HELLO:
                    return b.remaining() == HELLO_BYTES - 1 ? new Hello(b.getLong(), b.getInt()) : null;
                case SUMMARY_REQUEST:
                    return b.hasRemaining() ? null : new SummaryRequest();
                case SUMMARY:
                    return summaryPart(b);
                case MESSAGE:
                    return data(b);
                default:
                    return null;
            }
        } catch (BufferUnderflowException | IllegalArgumentException e) {
            return null;
        }
    }

    private static Frame summaryPart(ByteBuffer b) {
        long digest = b.getLong();
        int part = b.get() & 0xff;
        int parts = b.get() & 0xff;
        int n = b.getShort() & 0xffff;
        if (part >= parts || b.remaining() != n * ENTRY_BYTES) {
            return null;
        }
        long[] entries = new long[n];
        for (int i = 0; i < n; i++) {
            int source = b.getShort() & 0xffff;
            int seq = b.getInt();
            MessageId id = new MessageId(source, seq & ~DELIVERED_BIT);
            entries[i] = MessageStore.entry(id.key(), (seq & DELIVERED_BIT) != 0);
        }
        return new SummaryPart(digest, part, parts, entries);
    }

    private static Frame data(ByteBuffer b) {
        int source = b.getShort() & 0xffff;
        int seq = b.getInt();
        int destination = b.getShort() & 0xffff;
        long created = b.getLong();
        long lifetimeMs = b.getInt() & 0xffff_ffffL;
        int hops = b.get() & 0xff;
        int copies = b.getShort() & 0xffff;
        Message m = new Message(new MessageId(source, seq), destination, created, lifetimeMs * 1_000_000, b.remaining(),
                hops);
        return new Data(m, copies);
    }
}
