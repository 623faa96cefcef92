package org.collisionsim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.ByteBuffer;
import java.nio.channels.SelectionKey;
import java.nio.channels.Selector;
import java.nio.channels.ServerSocketChannel;
import java.nio.channels.SocketChannel;
import org.junit.jupiter.api.Test;

class TcpSendQueueTest {

    private static final long DEADLINE_NANOS = 10_000_000_000L;

    @Test
    void refusesFramesBeyondItsBound() {
        TcpSendQueue q = new TcpSendQueue(100);
        assertThat(q.offer(new byte[60])).isTrue();
        assertThat(q.offer(new byte[60])).isFalse();
        assertThat(q.offer(new byte[40])).isTrue();
        q.clear();
        assertThat(q.offer(new byte[100])).isTrue();
    }

    @Test
    void aPeerThatDoesNotReadGetsOpWriteAndLaterEveryByteInOrder() throws Exception {
        int frameLength = 16 * 1024;
        int frameCount = 1024; // 16 MiB: more than loopback socket buffers hold
        try (ServerSocketChannel server = ServerSocketChannel.open();
             Selector selector = Selector.open()) {
            server.bind(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0));
            try (SocketChannel client = SocketChannel.open(server.getLocalAddress());
                 SocketChannel peer = server.accept()) {
                client.configureBlocking(false);
                peer.configureBlocking(false);
                SelectionKey key = client.register(selector, SelectionKey.OP_READ);
                TcpSendQueue q = new TcpSendQueue(frameLength * frameCount);
                ByteArrayOutputStream sent = new ByteArrayOutputStream();
                for (int i = 0; i < frameCount; i++) {
                    byte[] frame = new byte[frameLength];
                    frame[0] = (byte) i;
                    frame[frameLength - 1] = (byte) (i >> 8);
                    assertThat(q.offer(frame)).isTrue();
                    sent.writeBytes(frame);
                }
                assertThat(q.offer(new byte[1])).isFalse();

                q.flush(client, key);
                assertThat(key.interestOps() & SelectionKey.OP_WRITE).isNotZero();
                assertThat(q.offer(new byte[1])).as("written bytes leave the bound").isTrue();
                sent.write(0);

                ByteArrayOutputStream received = new ByteArrayOutputStream();
                ByteBuffer buf = ByteBuffer.allocate(1 << 16);
                long deadline = System.nanoTime() + DEADLINE_NANOS;
                while (received.size() < sent.size() && System.nanoTime() < deadline) {
                    buf.clear();
                    int n = peer.read(buf);
                    received.write(buf.array(), 0, Math.max(n, 0));
                    q.flush(client, key);
                }
                assertThat(received.toByteArray()).isEqualTo(sent.toByteArray());
                assertThat(key.interestOps()).isEqualTo(SelectionKey.OP_READ);
            }
        }
    }
}
