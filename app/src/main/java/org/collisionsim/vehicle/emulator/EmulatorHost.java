package org.collisionsim.vehicle.emulator;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.PortUnreachableException;
import java.net.SocketAddress;
import java.nio.ByteBuffer;
import java.nio.channels.DatagramChannel;
import java.nio.channels.SelectionKey;
import java.nio.channels.Selector;
import java.nio.channels.ServerSocketChannel;
import java.nio.channels.SocketChannel;
import java.util.ArrayList;
import java.util.List;
import java.util.Queue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;
import org.collisionsim.clock.EventLoop;
import org.collisionsim.clock.SimClock;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mavlink.DroneState;
import org.collisionsim.mavlink.TcpSendQueue;

/**
 * Serves many {@link EmulatedCopter}s, each behind its own real socket, as SITL processes would (the {@code emulate}
 * command): one paced {@link EventLoop} on one thread polls every copter's socket while it waits and, every 20 ms
 * of simulated time, advances every copter and sends what they queued. The copters are touched only by that thread,
 * so the pure model needs no locks; calls from other threads are handed to it.
 */
public final class EmulatorHost implements AutoCloseable {

    /** SITL instance i serves TCP 5760 + 10·i. */
    public static final int SITL_BASE_PORT = 5760;
    private static final int MAX_DATAGRAM = 65_536;
    /** A TCP client that stops reading loses telemetry beyond this, as a full socket buffer would. */
    private static final int MAX_PENDING_TCP_BYTES = 256 * 1024;
    private static final long CALL_TIMEOUT_SECONDS = 5;

    private final EventLoop loop;
    private final SimClock clock;
    private final EmulatorOptions options;
    private final Consumer<String> warnings;
    private final CopterMaker maker;
    private final Selector selector;
    private final Thread thread;
    private final Queue<Runnable> tasks = new ConcurrentLinkedQueue<>();
    private final List<Entry> copters = new ArrayList<>();
    private final ByteBuffer readBuffer = ByteBuffer.allocate(MAX_DATAGRAM);
    private final AtomicLong badFramesOfClosed = new AtomicLong();
    private volatile boolean closed;

    /**
     * Starts serving at {@code speedup} simulated seconds per wall second (copters are added later).
     *
     * @param warnings where what goes wrong with a socket or a copter is said (the command's standard error)
     */
    public EmulatorHost(double speedup, EmulatorOptions options, Consumer<String> warnings) throws IOException {
        this.loop = EventLoop.paced(speedup);
        this.clock = loop;
        this.options = options;
        this.maker = new CopterMaker(options);
        this.selector = Selector.open();
        loop.addIo(this::poll);
        loop.every(CopterPort.PHYSICS_TICK, this::tick);
        this.warnings = warnings;
        loop.onFailure(line -> warnings.accept("emulator host: " + line));
        this.thread = new Thread(this::run, "emulator-host");
        thread.setDaemon(true);
        thread.start();
    }

    /** Where SITL's instance for this drone (1-based; instance droneId − 1) listens: 127.0.0.1:5760 + 10·(id − 1). */
    public static InetSocketAddress sitlTcpAddress(int droneId) {
        return new InetSocketAddress(InetAddress.getLoopbackAddress(), SITL_BASE_PORT + 10 * (droneId - 1));
    }

    /**
     * A copter on a UDP socket bound to 127.0.0.1 (ephemeral port) that sends to the controller, and answers
     * whoever last sent to it, as MAVProxy's {@code --out} link does.
     */
    public HostedCopter addUdp(GeoPoint home, double headingDeg, InetSocketAddress controller) throws IOException {
        DatagramChannel channel = DatagramChannel.open();
        try {
            channel.bind(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0));
            channel.configureBlocking(false);
            UdpCopter c = new UdpCopter(home, headingDeg, channel, controller);
            onLoop(() -> {
                c.key = channel.register(selector, SelectionKey.OP_READ, c);
                copters.add(c);
                return null;
            });
            return c;
        } catch (IOException | RuntimeException e) {
            channel.close();
            throw e;
        }
    }

    /**
     * A copter listening on TCP like a SITL instance; one client at a time, a new client is accepted after the
     * previous one disconnects. The copter keeps flying (and its stream rates) across clients.
     */
    public HostedCopter serveTcp(int droneId, GeoPoint home, double headingDeg, InetSocketAddress bind)
            throws IOException {
        return serveTcp(droneId, home, headingDeg, bind, null);
    }

    /**
     * As above, and if {@code udpOut} is not null the copter also sends its MAVLink to that UDP address from a port
     * of its own and answers whoever last sent to that port, as MAVProxy's {@code --out} does; its system id is
     * then the drone id, so that drones sharing one UDP address (QGroundControl's 14550) are told apart.
     */
    public HostedCopter serveTcp(int droneId, GeoPoint home, double headingDeg, InetSocketAddress bind,
                                 InetSocketAddress udpOut) throws IOException {
        ServerSocketChannel server = ServerSocketChannel.open();
        DatagramChannel out = null;
        try {
            server.bind(bind);
            server.configureBlocking(false);
            if (udpOut != null) {
                out = DatagramChannel.open();
                out.bind(new InetSocketAddress(udpOut.getAddress().isLoopbackAddress()
                        ? InetAddress.getLoopbackAddress() : null, 0));
                out.configureBlocking(false);
            }
            TcpCopter c = new TcpCopter(droneId, home, headingDeg, server,
                    udpOut == null ? options : options.withSystemId(droneId), out, udpOut);
            DatagramChannel udp = out;
            onLoop(() -> {
                c.serverKey = server.register(selector, SelectionKey.OP_ACCEPT, c);
                if (udp != null) {
                    c.udpKey = udp.register(selector, SelectionKey.OP_READ, c);
                }
                copters.add(c);
                return null;
            });
            return c;
        } catch (IOException | RuntimeException e) {
            server.close();
            if (out != null) {
                out.close();
            }
            throw new IOException("cannot serve drone " + droneId + " on TCP " + bind + ": " + e.getMessage(), e);
        }
    }

    /**
     * Serves drone n (1-based) on TCP 127.0.0.1:5760 + 10·(n − 1), like SITL instance n − 1, each also sending to
     * {@code udpOut} (null: none) with its number as system id, until each returned copter (or this host) is closed.
     */
    public List<HostedCopter> serveSitlPorts(List<GeoPoint> homes, List<Double> headingsDeg, InetSocketAddress udpOut)
            throws IOException {
        List<HostedCopter> served = new ArrayList<>();
        try {
            for (int i = 0; i < homes.size(); i++) {
                served.add(serveTcp(i + 1, homes.get(i), headingsDeg.get(i), sitlTcpAddress(i + 1), udpOut));
            }
        } catch (IOException e) {
            served.forEach(HostedCopter::close);
            throw e;
        }
        return served;
    }

    public int copterCount() {
        try {
            return onLoop(copters::size);
        } catch (IOException e) {
            return 0;
        }
    }

    /** Bad frames received by all copters, closed ones included. */
    public long badFrames() {
        try {
            return badFramesOfClosed.get() + onLoop(() -> copters.stream().mapToLong(c -> c.port.badFrames()).sum());
        } catch (IOException e) {
            return badFramesOfClosed.get();
        }
    }

    /** Closes every copter's socket and stops the thread. */
    @Override
    public void close() {
        if (closed) {
            return;
        }
        closed = true;
        selector.wakeup();
        try {
            thread.join(TimeUnit.SECONDS.toMillis(CALL_TIMEOUT_SECONDS));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    // ---------------------------------------------------------------- the loop thread

    private interface LoopCall<T> {
        T call() throws IOException;
    }

    /** Runs a call on the loop thread and waits for it (copters and the selector belong to that thread). */
    private <T> T onLoop(LoopCall<T> call) throws IOException {
        if (Thread.currentThread() == thread) {
            return call.call();
        }
        if (closed) {
            throw new IOException("emulator host is closed");
        }
        CompletableFuture<T> result = new CompletableFuture<>();
        tasks.add(() -> {
            try {
                result.complete(call.call());
            } catch (IOException | RuntimeException e) {
                result.completeExceptionally(e);
            }
        });
        selector.wakeup();
        try {
            return result.get(CALL_TIMEOUT_SECONDS, TimeUnit.SECONDS);
        } catch (ExecutionException e) {
            if (e.getCause() instanceof IOException io) {
                throw io;
            }
            throw new IOException(e.getCause());
        } catch (TimeoutException e) {
            throw new IOException("emulator host did not answer within " + CALL_TIMEOUT_SECONDS + " s");
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException("interrupted", e);
        }
    }

    private void run() {
        try {
            while (!closed) {
                loop.idle();
            }
        } finally {
            for (Entry c : new ArrayList<>(copters)) {
                c.shutDown(null);
            }
            try {
                selector.close();
            } catch (IOException e) {
                warnings.accept("emulator selector did not close: " + e);
            }
            for (Runnable r; (r = tasks.poll()) != null; ) {
                r.run();
            }
            loop.close();
        }
    }

    /** The copters' sockets and the calls handed over from other threads, waiting at most {@code waitWallNanos}. */
    private boolean poll(long waitWallNanos) throws IOException {
        int ready = waitWallNanos <= 0 ? selector.selectNow()
                : selector.select(Math.max(1, (waitWallNanos + 999_999) / 1_000_000));
        boolean handled = ready > 0;
        for (Runnable r; (r = tasks.poll()) != null; ) {
            r.run();
            handled = true;
        }
        for (SelectionKey key : selector.selectedKeys()) {
            ((Entry) key.attachment()).onReady(key);
        }
        selector.selectedKeys().clear();
        return handled;
    }

    private void tick() {
        long now = clock.nanos();
        for (Entry c : new ArrayList<>(copters)) {
            try {
                c.copter.advanceTo(now);
                c.flush();
                c.state = c.copter.snapshot();
            } catch (RuntimeException e) {
                c.shutDown("emulated copter failed: " + e);
            }
        }
    }

    /** One copter, its codec and socket(s); every method except the HostedCopter ones runs on the loop thread. */
    private abstract class Entry implements HostedCopter {
        final EmulatedCopter copter;
        final CopterPort port;
        final CompletableFuture<String> died = new CompletableFuture<>();
        volatile DroneState state;
        private boolean shut;

        Entry(GeoPoint home, double headingDeg) {
            this(home, headingDeg, options);
        }

        Entry(GeoPoint home, double headingDeg, EmulatorOptions options) {
            copter = maker.make(home, headingDeg, options, clock.nanos());
            port = new CopterPort(copter);
            state = copter.snapshot();
        }

        abstract void onReady(SelectionKey key);

        /** Sends one encoded frame to the current peer, if any. */
        abstract void send(byte[] frame) throws IOException;

        abstract void closeSockets();

        void received(byte[] data, int length) {
            port.received(data, length, clock.nanos());
            flush();
        }

        void flush() {
            for (byte[] frame : port.outgoing()) {
                try {
                    send(frame);
                } catch (PortUnreachableException e) {
                    // nobody listens at the controller's address yet: datagrams are lost, as with SITL
                } catch (IOException e) {
                    shutDown("socket failed: " + e.getMessage());
                    return;
                }
            }
        }

        /**
         * Handles every datagram waiting on the socket; returns the last sender (whom the copter answers, as
         * MAVProxy's --out does), or null if there was none. A failed socket shuts the copter down.
         */
        SocketAddress receiveDatagrams(DatagramChannel socket, String what) {
            SocketAddress last = null;
            try {
                for (SocketAddress from; (from = receive(socket)) != null; ) {
                    last = from;
                    received(readBuffer.array(), readBuffer.position());
                }
            } catch (PortUnreachableException e) {
                // an ICMP echo of an earlier datagram (nobody listened yet): not a failure of this socket
            } catch (IOException e) {
                shutDown(what + " failed: " + e.getMessage());
            }
            return last;
        }

        private SocketAddress receive(DatagramChannel socket) throws IOException {
            readBuffer.clear();
            return socket.receive(readBuffer);
        }

        /** Removes the copter; a reason completes {@link #died()}, null is a normal close. */
        void shutDown(String reason) {
            if (shut) {
                return;
            }
            shut = true;
            copters.remove(this);
            badFramesOfClosed.addAndGet(port.badFrames());
            closeSockets();
            if (reason != null) {
                died.complete(reason);
            }
        }

        @Override
        public CompletableFuture<String> died() {
            return died;
        }

        @Override
        public DroneState state() {
            return state;
        }

        @Override
        public long badFrames() {
            return port.badFrames(); // a volatile counter: no need to ask the loop thread
        }

        @Override
        public void close() {
            if (closed) {
                return;
            }
            try {
                onLoop(() -> {
                    shutDown(null);
                    return null;
                });
            } catch (IOException e) {
                warnings.accept("emulated copter did not close cleanly: " + e.getMessage());
            }
        }
    }

    private final class UdpCopter extends Entry {
        private final DatagramChannel channel;
        private final InetSocketAddress local;
        private SocketAddress peer;
        SelectionKey key;

        UdpCopter(GeoPoint home, double headingDeg, DatagramChannel channel, InetSocketAddress controller)
                throws IOException {
            super(home, headingDeg);
            this.channel = channel;
            this.local = (InetSocketAddress) channel.getLocalAddress();
            this.peer = controller;
        }

        @Override
        public InetSocketAddress localAddress() {
            return local;
        }

        @Override
        void onReady(SelectionKey k) {
            SocketAddress from = receiveDatagrams(channel, "UDP socket");
            if (from != null) {
                peer = from;
            }
        }

        @Override
        void send(byte[] frame) throws IOException {
            if (peer != null) {
                channel.send(ByteBuffer.wrap(frame), peer);
            }
        }

        @Override
        void closeSockets() {
            if (key != null) {
                key.cancel();
            }
            try {
                channel.close();
            } catch (IOException e) {
                warnings.accept("UDP socket did not close: " + e.getMessage());
            }
        }
    }

    private final class TcpCopter extends Entry {
        private final int droneId;
        private final ServerSocketChannel server;
        private final InetSocketAddress local;
        private final TcpSendQueue pendingOut = new TcpSendQueue(MAX_PENDING_TCP_BYTES);
        /** The {@code --out} link, or null. */
        private final DatagramChannel udp;
        private SocketAddress udpPeer;
        SelectionKey serverKey;
        SelectionKey udpKey;
        private SocketChannel client;
        private SelectionKey clientKey;

        TcpCopter(int droneId, GeoPoint home, double headingDeg, ServerSocketChannel server, EmulatorOptions options,
                  DatagramChannel udp, InetSocketAddress udpOut) throws IOException {
            super(home, headingDeg, options);
            this.droneId = droneId;
            this.server = server;
            this.local = (InetSocketAddress) server.getLocalAddress();
            this.udp = udp;
            this.udpPeer = udpOut;
        }

        @Override
        public InetSocketAddress localAddress() {
            return local;
        }

        @Override
        void onReady(SelectionKey k) {
            if (k == serverKey) {
                accept();
                return;
            }
            if (k == udpKey) {
                readUdp();
                return;
            }
            if (!k.isValid()) {
                return;
            }
            if (k.isWritable()) {
                writePending();
            }
            if (k.isValid() && k.isReadable()) {
                readClient();
            }
        }

        private void accept() {
            try {
                SocketChannel c = server.accept();
                if (c == null) {
                    return;
                }
                c.configureBlocking(false);
                client = c;
                clientKey = c.register(selector, SelectionKey.OP_READ, this);
                serverKey.interestOps(0);
            } catch (IOException e) {
                shutDown("TCP server of drone " + droneId + " failed: " + e.getMessage());
            }
        }

        private void readClient() {
            try {
                while (client != null) {
                    readBuffer.clear();
                    int n = client.read(readBuffer);
                    if (n < 0) {
                        dropClient();
                        return;
                    }
                    if (n == 0) {
                        return;
                    }
                    received(readBuffer.array(), n);
                }
            } catch (IOException e) {
                dropClient();
            }
        }

        private void readUdp() {
            SocketAddress from = receiveDatagrams(udp, "UDP --out socket of drone " + droneId);
            if (from != null) {
                udpPeer = from;
            }
        }

        @Override
        void send(byte[] frame) throws IOException {
            if (client != null && pendingOut.offer(frame)) {
                writePending();
            }
            if (udp != null) {
                udp.send(ByteBuffer.wrap(frame), udpPeer);
            }
        }

        private void writePending() {
            try {
                pendingOut.flush(client, clientKey);
            } catch (IOException e) {
                dropClient();
            }
        }

        /** The client went away: the copter keeps flying and waits for the next one. */
        private void dropClient() {
            if (client == null) {
                return;
            }
            clientKey.cancel();
            try {
                client.close();
            } catch (IOException e) {
                warnings.accept("TCP client socket did not close: " + e.getMessage());
            }
            client = null;
            clientKey = null;
            pendingOut.clear();
            if (serverKey.isValid()) {
                serverKey.interestOps(SelectionKey.OP_ACCEPT);
            }
        }

        @Override
        void closeSockets() {
            dropClient();
            if (serverKey != null) {
                serverKey.cancel();
            }
            if (udp != null) {
                try {
                    udp.close();
                } catch (IOException e) {
                    warnings.accept("UDP --out socket did not close: " + e.getMessage());
                }
            }
            try {
                server.close();
            } catch (IOException e) {
                warnings.accept("TCP server socket did not close: " + e.getMessage());
            }
        }
    }
}
