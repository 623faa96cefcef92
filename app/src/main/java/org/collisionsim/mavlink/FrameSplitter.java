package org.collisionsim.mavlink;

import java.util.Arrays;

/**
 * Cuts a byte stream (TCP reads, or datagrams, which SITL may cut mid-frame) into whole MAVLink 1/2 frames and
 * keeps a partial frame until its rest arrives: dronefleet's reader loses a partial frame at end of input.
 * Frames are handed over in place, without copying. A frame the sink rejects is rescanned from its second
 * byte, since its length byte may be the corrupt one. Counts what is lost: each rejected frame (not those
 * found inside one already counted) and each run of bytes outside any frame. One thread feeds it.
 */
final class FrameSplitter {

    /** Takes one candidate frame, valid only during the call; false if it is no valid frame after all. */
    interface FrameSink {
        boolean accept(byte[] buf, int off, int length);
    }

    static final int MAX_FRAME_LENGTH = 280;
    static final int STX_V1 = 0xFE;
    private static final int STX_V2 = 0xFD;
    private static final int V1_OVERHEAD = 8;
    private static final int V2_OVERHEAD = 12;
    private static final int V2_SIGNED_FLAG = 0x01;
    private static final int V2_SIGNATURE_LENGTH = 13;

    private final FrameSink sink;
    private byte[] pending = new byte[2 * MAX_FRAME_LENGTH];
    private int pendingLength;
    /** How many of the pending bytes belong to a rejected frame already counted. */
    private int rejectedCarry;
    /** The last byte scanned was skipped garbage: more garbage continues the same (counted) run. */
    private boolean inGarbage;
    // written by the feeding thread only, read by anyone for statistics
    private volatile long dropped;

    FrameSplitter(FrameSink sink) {
        this.sink = sink;
    }

    /**
     * The sender's system id in the frame that starts a datagram (MAVProxy sends whole frames), or -1 if the
     * datagram does not start with a MAVLink 1 or 2 header.
     */
    static int systemId(byte[] datagram, int length) {
        if (length >= V1_OVERHEAD && (datagram[0] & 0xFF) == STX_V1) {
            return datagram[3] & 0xFF;
        }
        if (length >= V2_OVERHEAD && (datagram[0] & 0xFF) == STX_V2) {
            return datagram[5] & 0xFF;
        }
        return -1;
    }

    /** Adds bytes and passes every frame now complete to the sink, in order. */
    void feed(byte[] data, int off, int count) {
        if (pendingLength == 0) {
            // the usual case (whole frames per read): scan the caller's bytes, keep only a partial tail
            int used = scan(data, off, off + count);
            keep(data, used, off + count - used);
            return;
        }
        if (pendingLength + count > pending.length) {
            pending = Arrays.copyOf(pending, Math.max(pending.length * 2, pendingLength + count));
        }
        System.arraycopy(data, off, pending, pendingLength, count);
        pendingLength += count;
        int used = scan(pending, 0, pendingLength);
        keep(pending, used, pendingLength - used);
    }

    /** Frames rejected by the sink plus runs of garbage. */
    long dropped() {
        return dropped;
    }

    /** Passes the whole frames in buf[start, end) to the sink; returns where the unfinished rest begins. */
    private int scan(byte[] buf, int start, int end) {
        int rejectedEnd = start + rejectedCarry;
        int pos = start;
        while (pos < end) {
            int stx = buf[pos] & 0xFF;
            if (stx != STX_V1 && stx != STX_V2) {
                if (pos >= rejectedEnd) {
                    if (!inGarbage) {
                        dropped++;
                    }
                    inGarbage = true;
                }
                pos++;
                continue;
            }
            int length = frameLength(buf, pos, end);
            if (length < 0 || pos + length > end) {
                break; // the rest of this frame has not arrived yet
            }
            inGarbage = false;
            if (sink.accept(buf, pos, length)) {
                rejectedEnd = pos;
                pos += length;
            } else {
                if (pos >= rejectedEnd) {
                    dropped++;
                }
                rejectedEnd = Math.max(rejectedEnd, pos + length);
                pos++;
            }
        }
        rejectedCarry = Math.max(0, rejectedEnd - pos);
        return pos;
    }

    /** Total length of the frame starting at pos, or -1 while its header is incomplete. */
    private static int frameLength(byte[] buf, int pos, int end) {
        if (pos + 3 > end) {
            return -1;
        }
        int payloadLength = buf[pos + 1] & 0xFF;
        if ((buf[pos] & 0xFF) == STX_V1) {
            return payloadLength + V1_OVERHEAD;
        }
        boolean signed = (buf[pos + 2] & V2_SIGNED_FLAG) != 0;
        return payloadLength + V2_OVERHEAD + (signed ? V2_SIGNATURE_LENGTH : 0);
    }

    /** The unfinished rest is shorter than one frame, so it always fits. */
    private void keep(byte[] src, int from, int length) {
        System.arraycopy(src, from, pending, 0, length); // arraycopy handles the overlap when src is pending
        pendingLength = length;
    }
}
