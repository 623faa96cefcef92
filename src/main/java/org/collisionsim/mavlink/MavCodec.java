package org.collisionsim.mavlink;

import io.dronefleet.mavlink.Mavlink2Message;
import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.ardupilotmega.ArdupilotmegaDialect;
import java.io.ByteArrayOutputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.List;

/**
 * One drone's MAVLink codec: bytes in, messages out, and back. The dronefleet connection reads from a queue that
 * holds exactly one whole frame at a time, so its end-of-input always falls on a frame boundary; a frame it
 * rejects (bad CRC, unknown message) is counted as dropped instead of vanishing silently. Not thread-safe: the
 * I/O thread owns it.
 */
final class MavCodec {

    static final int GCS_SYSTEM_ID = 255;
    static final int GCS_COMPONENT_ID = 190;

    private final FrameSplitter splitter = new FrameSplitter();
    private final FrameInput input = new FrameInput();
    private final ByteArrayOutputStream output = new ByteArrayOutputStream(300);
    private final MavlinkConnection connection = CachedPayloadCodec.install(MavlinkConnection.builder(input, output)
            .defaultDialect(new ArdupilotmegaDialect())
            .build());
    // written by the I/O thread only, read by anyone for statistics
    private volatile long received;
    private volatile long dropped;
    private volatile long sent;
    private boolean peerSpeaksV2;

    /** Decodes every whole frame now available. */
    List<MavlinkMessage<?>> decode(byte[] data, int off, int count) {
        List<MavlinkMessage<?>> messages = new ArrayList<>();
        long skippedBefore = splitter.skippedBytes();
        for (byte[] frame : splitter.feed(data, off, count)) {
            input.set(frame);
            try {
                MavlinkMessage<?> message = connection.next();
                received++;
                peerSpeaksV2 = message instanceof Mavlink2Message;
                messages.add(message);
            } catch (EOFException rejected) {
                dropped++;
            } catch (IOException e) {
                throw new UncheckedIOException(e); // reading from memory cannot fail
            }
        }
        if (splitter.skippedBytes() > skippedBefore) {
            dropped++; // one run of garbage between frames
        }
        return messages;
    }

    /** Encodes a message from the ground station, in the MAVLink version the drone last spoke. */
    byte[] encode(Object payload) {
        output.reset();
        try {
            if (peerSpeaksV2) {
                connection.send2(GCS_SYSTEM_ID, GCS_COMPONENT_ID, payload);
            } else {
                connection.send1(GCS_SYSTEM_ID, GCS_COMPONENT_ID, payload);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        sent++;
        return output.toByteArray();
    }

    boolean peerSpeaksV2() {
        return peerSpeaksV2;
    }

    long received() {
        return received;
    }

    long dropped() {
        return dropped;
    }

    long sent() {
        return sent;
    }

    /** A stream over the current frame that reports end of input once it is consumed. */
    private static final class FrameInput extends InputStream {
        private byte[] frame = new byte[0];
        private int pos;

        void set(byte[] f) {
            frame = f;
            pos = 0;
        }

        @Override
        public int read() {
            return pos < frame.length ? frame[pos++] & 0xFF : -1;
        }

        @Override
        public int read(byte[] b, int off, int n) {
            if (n == 0) {
                return 0;
            }
            if (pos >= frame.length) {
                return -1;
            }
            int k = Math.min(n, frame.length - pos);
            System.arraycopy(frame, pos, b, off, k);
            pos += k;
            return k;
        }

        @Override
        public int available() {
            return frame.length - pos;
        }
    }
}
