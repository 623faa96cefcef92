package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.Mavlink2Message;
import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.MavlinkMessage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.collisionsim.mavlink.CachedPayloadCodec;

/**
 * MAVLink framing for one link, over dronefleet's stream API. dronefleet's reader throws EOFException when its
 * stream runs dry and forgets a half-read frame, so bytes (TCP chunks or UDP datagrams) are collected here and
 * handed to it one complete frame at a time. Frames it rejects (bad checksum, unknown message) are counted.
 * Answers in MAVLink 1 once the peer is heard speaking it, as ArduPilot does; MAVLink 2 otherwise.
 */
final class MavlinkFrameCodec {

    private static final int STX_V1 = 0xFE;
    private static final int STX_V2 = 0xFD;
    private static final int V1_OVERHEAD = 8;
    private static final int V2_OVERHEAD = 12;
    private static final int V2_SIGNATURE = 13;

    private final FrameInput input = new FrameInput();
    private final ByteArrayOutputStream output = new ByteArrayOutputStream(300);
    private final MavlinkConnection connection = CachedPayloadCodec.install(MavlinkConnection.create(input, output));
    private byte[] pending = new byte[300];
    private int pendingLength;
    private long badFrames;
    private boolean peerSpeaksV1;

    /** Adds received bytes and returns the messages they complete. */
    List<MavlinkMessage<?>> decode(byte[] data, int offset, int length) {
        if (pendingLength + length > pending.length) {
            pending = Arrays.copyOf(pending, Math.max(pending.length * 2, pendingLength + length));
        }
        System.arraycopy(data, offset, pending, pendingLength, length);
        pendingLength += length;
        List<MavlinkMessage<?>> messages = new ArrayList<>(2);
        int pos = 0;
        while (pos < pendingLength) {
            int stx = pending[pos] & 0xFF;
            if (stx != STX_V1 && stx != STX_V2) {
                pos++;
                continue;
            }
            int frameLength = frameLength(pos);
            if (frameLength < 0 || pos + frameLength > pendingLength) {
                break;
            }
            MavlinkMessage<?> m = decodeFrame(pos, frameLength);
            if (m == null) {
                badFrames++;
                pos++;
            } else {
                peerSpeaksV1 = !(m instanceof Mavlink2Message);
                messages.add(m);
                pos += frameLength;
            }
        }
        System.arraycopy(pending, pos, pending, 0, pendingLength - pos);
        pendingLength -= pos;
        return messages;
    }

    /** Length of the frame starting at pos, or -1 while its header is incomplete. */
    private int frameLength(int pos) {
        if (pos + 3 > pendingLength) {
            return -1;
        }
        int payloadLength = pending[pos + 1] & 0xFF;
        if ((pending[pos] & 0xFF) == STX_V1) {
            return payloadLength + V1_OVERHEAD;
        }
        boolean signed = (pending[pos + 2] & 0x01) != 0;
        return payloadLength + V2_OVERHEAD + (signed ? V2_SIGNATURE : 0);
    }

    private MavlinkMessage<?> decodeFrame(int pos, int length) {
        input.set(pending, pos, length);
        try {
            return connection.next();
        } catch (IOException | RuntimeException e) {
            // EOF: dronefleet dropped the frame (checksum, unknown id); a payload it cannot deserialize is as bad
            return null;
        }
    }

    /** One frame carrying the payload, in the peer's MAVLink version. */
    byte[] encode(int systemId, int componentId, Object payload) {
        output.reset();
        try {
            if (peerSpeaksV1) {
                connection.send1(systemId, componentId, payload);
            } else {
                connection.send2(systemId, componentId, payload);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return output.toByteArray();
    }

    long badFrames() {
        return badFrames;
    }

    /** The bytes of the frame being decoded; empty (end of stream) once read. */
    private static final class FrameInput extends InputStream {
        private byte[] buf = new byte[0];
        private int pos;
        private int end;

        void set(byte[] b, int offset, int length) {
            buf = b;
            pos = offset;
            end = offset + length;
        }

        @Override
        public int read() {
            return pos < end ? buf[pos++] & 0xFF : -1;
        }

        @Override
        public int read(byte[] b, int off, int len) {
            if (pos >= end) {
                return -1;
            }
            int n = Math.min(len, end - pos);
            System.arraycopy(buf, pos, b, off, n);
            pos += n;
            return n;
        }
    }
}
