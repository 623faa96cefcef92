package org.collisionsim.mavlink;

import io.dronefleet.mavlink.Mavlink2Message;
import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.MavlinkDialect;
import io.dronefleet.mavlink.annotations.MavlinkMessageInfo;
import io.dronefleet.mavlink.ardupilotmega.ArdupilotmegaDialect;
import io.dronefleet.mavlink.protocol.util.CrcX25;
import java.io.ByteArrayOutputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.BitSet;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.IntPredicate;

/**
 * One link's MAVLink codec, used by both ends (controller and emulator): bytes in, messages out, and back.
 * The dronefleet reader reads from a stream that holds exactly one whole frame at a time (cut by a
 * {@link FrameSplitter}), so its end of input always falls on a frame boundary; a frame it rejects (bad CRC,
 * unknown message) is counted as dropped instead of vanishing silently. Sends with this end's ids and the
 * link's own sequence, in the MAVLink version the peer last spoke (as ArduPilot answers). Not
 * thread-safe: the loop's thread owns it; the counters may be read from anywhere.
 */
public final class MavCodec {

    /** The MAVLink version to send in before anything has been heard from the peer. */
    public enum Version { V1, V2 }

    /** MAVProxy's ids, which the controller uses too. */
    public static final int GCS_SYSTEM_ID = 255;
    public static final int GCS_COMPONENT_ID = 190;

    private static final MavlinkDialect DIALECT = new ArdupilotmegaDialect();
    /** Bytes before the payload: STX, length, (v2: flags,) sequence, system, component, message id. */
    private static final int V1_HEADER = 6;
    private static final int V2_HEADER = 10;

    private final int systemId;
    private final int componentId;
    private final IntPredicate reads;
    /** CRC_EXTRA by message id, -1 for an id the dialect does not know. */
    private final Map<Integer, Integer> crcExtra = new HashMap<>();
    private final FrameSplitter splitter = new FrameSplitter(this::decodeFrame);
    private final FrameInput input = new FrameInput();
    private final ByteArrayOutputStream output = new ByteArrayOutputStream(FrameSplitter.MAX_FRAME_LENGTH);
    /** Apart from the reader, so that restarting the reader keeps the link's sequence. */
    private final MavlinkConnection writer =
            CachedPayloadCodec.install(MavlinkConnection.create(InputStream.nullInputStream(), output));
    private MavlinkConnection reader = newReader();
    /** What the frames of the current {@link #decode} call gave; allocated only when there is one. */
    private List<MavlinkMessage<?>> decoded = List.of();
    private boolean sendV2;
    // written by the loop's thread only, read by anyone for statistics
    private volatile long received;
    private volatile long sent;

    public MavCodec(int systemId, int componentId, Version untilPeerHeard) {
        this(systemId, componentId, untilPeerHeard, id -> true);
    }

    /**
     * As above, decoding only the messages this end reads: a frame of another message whose checksum is right is
     * counted as received and not decoded (decoding a payload is most of the controller's CPU, and SITL's streams
     * carry many messages the controller never reads); one whose checksum is wrong is rejected as before.
     *
     * @param reads MAVLink message ids to decode
     */
    public MavCodec(int systemId, int componentId, Version untilPeerHeard, IntPredicate reads) {
        this.systemId = systemId;
        this.componentId = componentId;
        this.sendV2 = untilPeerHeard == Version.V2;
        this.reads = reads;
    }

    /** The message ids of these dronefleet payload classes (for {@code reads}). */
    public static IntPredicate ids(Set<Class<?>> payloads) {
        BitSet ids = new BitSet(); // tested for every frame received: no boxing
        payloads.forEach(c -> ids.set(c.getAnnotation(MavlinkMessageInfo.class).id()));
        return ids::get;
    }

    /** Adds received bytes (a TCP read or a datagram) and returns the messages they complete, in order. */
    public List<MavlinkMessage<?>> decode(byte[] data, int off, int count) {
        splitter.feed(data, off, count);
        List<MavlinkMessage<?>> messages = decoded;
        decoded = List.of();
        return messages;
    }

    /** One frame carrying the payload. */
    public byte[] encode(Object payload) {
        output.reset();
        try {
            if (sendV2) {
                writer.send2(systemId, componentId, payload);
            } else {
                writer.send1(systemId, componentId, payload);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e); // writing to memory cannot fail
        }
        sent++;
        return output.toByteArray();
    }

    /** Frames decoded. */
    public long received() {
        return received;
    }

    /** Frames encoded. */
    public long sent() {
        return sent;
    }

    /** Frames rejected (bad CRC, unknown message) plus runs of bytes outside any frame. */
    public long dropped() {
        return splitter.dropped();
    }

    private boolean decodeFrame(byte[] buf, int off, int length) {
        boolean v2 = (buf[off] & 0xFF) != FrameSplitter.STX_V1;
        int id = v2 ? (buf[off + 7] & 0xFF) | (buf[off + 8] & 0xFF) << 8 | (buf[off + 9] & 0xFF) << 16
                : buf[off + 5] & 0xFF;
        if (!reads.test(id) && checksumRight(buf, off, id, v2)) {
            received++;
            sendV2 = v2;
            return true;
        }
        input.set(buf, off, length);
        MavlinkMessage<?> message;
        try {
            message = reader.next();
        } catch (EOFException rejected) {
            return false; // dronefleet skipped the frame (bad CRC, unknown id) and ran out of input
        } catch (IOException | RuntimeException e) {
            // a payload it cannot read is as bad, and must not stop the loop's thread; its reader state is unknown
            reader = newReader();
            return false;
        }
        if (!isFrame(message, buf, off)) {
            // dronefleet rejected the frame and found another inside it (a corrupt length byte), keeping the rest
            // buffered: restart it, and let the splitter rescan so that inner frames come once and in order
            reader = newReader();
            return false;
        }
        received++;
        sendV2 = message instanceof Mavlink2Message;
        if (decoded.isEmpty()) {
            decoded = new ArrayList<>(4);
        }
        decoded.add(message);
        return true;
    }

    /**
     * Whether the message came from the frame at buf[off] itself. Frames of one sender within a frame's length
     * of each other have distinct sequence numbers, so the header identifies the frame.
     */
    private static boolean isFrame(MavlinkMessage<?> message, byte[] buf, int off) {
        int header = (buf[off] & 0xFF) == FrameSplitter.STX_V1 ? off + 2 : off + 4;
        return message.getSequence() == (buf[header] & 0xFF)
                && message.getOriginSystemId() == (buf[header + 1] & 0xFF)
                && message.getOriginComponentId() == (buf[header + 2] & 0xFF);
    }

    /** The frame's CRC against its message's CRC_EXTRA (dronefleet's); false for a message the dialect lacks. */
    private boolean checksumRight(byte[] buf, int off, int id, boolean v2) {
        Integer extra = crcExtra.computeIfAbsent(id, k -> {
            Class<?> payload = DIALECT.resolve(k);
            return payload == null ? -1 : payload.getAnnotation(MavlinkMessageInfo.class).crc();
        });
        if (extra < 0) {
            return false;
        }
        // X.25 over the header after STX and the payload, then CRC_EXTRA; stored little-endian after the payload
        int end = off + (v2 ? V2_HEADER : V1_HEADER) + (buf[off + 1] & 0xFF);
        CrcX25 crc = new CrcX25();
        crc.accumulate(buf, off + 1, end);
        crc.accumulate(extra);
        return crc.get() == ((buf[end] & 0xFF) | (buf[end + 1] & 0xFF) << 8);
    }

    private MavlinkConnection newReader() {
        return CachedPayloadCodec.install(MavlinkConnection.builder(input, OutputStream.nullOutputStream())
                .defaultDialect(DIALECT)
                .build());
    }

    /** The bytes of the frame being decoded; end of input once they are read. */
    private static final class FrameInput extends InputStream {
        private byte[] buf = new byte[0];
        private int pos;
        private int end;

        void set(byte[] b, int off, int length) {
            buf = b;
            pos = off;
            end = off + length;
        }

        @Override
        public int read() {
            return pos < end ? buf[pos++] & 0xFF : -1;
        }

        @Override
        public int read(byte[] b, int off, int n) {
            if (n == 0) {
                return 0;
            }
            if (pos >= end) {
                return -1;
            }
            int k = Math.min(n, end - pos);
            System.arraycopy(buf, pos, b, off, k);
            pos += k;
            return k;
        }

        @Override
        public int available() {
            return end - pos;
        }
    }
}
