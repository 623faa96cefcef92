package org.collisionsim.mavlink;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.SelectionKey;
import java.nio.channels.SocketChannel;
import java.util.ArrayDeque;

/**
 * Frames waiting for a non-blocking TCP socket, for both ends of a TCP link (controller and emulator). Bounded,
 * as a socket buffer is: a peer that stops reading makes frames beyond the bound be refused, not pile up.
 * Not thread-safe: the selector thread owns it.
 */
public final class TcpSendQueue {

    private final int maxBytes;
    private final ArrayDeque<ByteBuffer> frames = new ArrayDeque<>();
    private int bytes;

    /** @param maxBytes unwritten bytes it holds at most */
    public TcpSendQueue(int maxBytes) {
        this.maxBytes = maxBytes;
    }

    /** Queues a frame; false (and nothing queued) if that would pass the bound. */
    public boolean offer(byte[] frame) {
        if (bytes + frame.length > maxBytes) {
            return false;
        }
        frames.add(ByteBuffer.wrap(frame));
        bytes += frame.length;
        return true;
    }

    /**
     * Writes what the socket takes now; asks the key for OP_WRITE while something is left, and for OP_READ only
     * once all is written.
     */
    public void flush(SocketChannel channel, SelectionKey key) throws IOException {
        while (!frames.isEmpty()) {
            ByteBuffer b = frames.peek();
            bytes -= channel.write(b);
            if (b.hasRemaining()) {
                key.interestOps(SelectionKey.OP_READ | SelectionKey.OP_WRITE);
                return;
            }
            frames.poll();
        }
        if (key.isValid()) {
            key.interestOps(SelectionKey.OP_READ);
        }
    }

    /** Forgets every queued frame (the connection is gone). */
    public void clear() {
        frames.clear();
        bytes = 0;
    }
}
