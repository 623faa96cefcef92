package org.collisionsim.mavlink;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Cuts a byte stream (TCP reads, or datagrams) into whole MAVLink 1/2 frames, keeping a partial frame until its
 * rest arrives. Needed because the codec's own reader consumes a partial frame at end of input and loses it.
 * Bytes before a start marker are skipped and counted.
 */
final class FrameSplitter {

    private static final int MAGIC_V1 = 0xFE;
    private static final int MAGIC_V2 = 0xFD;
    private static final int SIGNED_FLAG = 0x01;
    private static final int SIGNATURE_LENGTH = 13;

    private byte[] buf = new byte[512];
    private int len;
    private long skippedBytes;

    /** Appends bytes and returns the frames now complete, in order. */
    List<byte[]> feed(byte[] data, int off, int count) {
        if (len + count > buf.length) {
            buf = Arrays.copyOf(buf, Math.max(buf.length * 2, len + count));
        }
        System.arraycopy(data, off, buf, len, count);
        len += count;
        List<byte[]> frames = new ArrayList<>();
        int pos = 0;
        while (pos < len) {
            int magic = buf[pos] & 0xFF;
            if (magic != MAGIC_V1 && magic != MAGIC_V2) {
                pos++;
                skippedBytes++;
                continue;
            }
            int frameLength = frameLength(pos);
            if (frameLength < 0 || pos + frameLength > len) {
                break; // the rest of this frame has not arrived yet
            }
            frames.add(Arrays.copyOfRange(buf, pos, pos + frameLength));
            pos += frameLength;
        }
        System.arraycopy(buf, pos, buf, 0, len - pos);
        len -= pos;
        return frames;
    }

    /** Total length of the frame starting at {@code pos}, or -1 while its header is incomplete. */
    private int frameLength(int pos) {
        if (pos + 3 > len) {
            return -1;
        }
        int payloadLength = buf[pos + 1] & 0xFF;
        if ((buf[pos] & 0xFF) == MAGIC_V1) {
            return 6 + payloadLength + 2;
        }
        boolean signed = (buf[pos + 2] & SIGNED_FLAG) != 0;
        return 10 + payloadLength + 2 + (signed ? SIGNATURE_LENGTH : 0);
    }

    long skippedBytes() {
        return skippedBytes;
    }
}
