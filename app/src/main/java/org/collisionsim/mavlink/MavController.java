package org.collisionsim.mavlink;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.StandardSocketOptions;
import java.nio.ByteBuffer;
import java.nio.channels.DatagramChannel;
import java.nio.channels.SelectionKey;
import java.nio.channels.Selector;
import java.nio.channels.SocketChannel;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ScheduledFuture;
import java.util.function.Consumer;
import java.time.Duration;
import org.collisionsim.clock.EventLoop;
import org.collisionsim.vehicle.MavEndpoint;
import org.collisionsim.vehicle.MemoryLink;

/**
 * The MAVLink engine (SPEC §2, §5), on the run's {@link EventLoop}: every drone is ticked by one periodic event,
 * and reached either by an in-memory {@link MemoryLink} (the emulator) or by sockets, which the loop polls while it
 * waits ({@link #openSockets}): one NIO selector over one UDP socket (drones told apart by their source address:
 * every SITL is system 1) and TCP connections to SITL's 5760 + 10·n. Both go through the same {@link Drone} logic,
 * on the loop's thread; nothing here has a thread of its own.
 */
public final class MavController implements AutoCloseable {

    /** How often every drone's timeouts, heartbeats and overrides are looked at. */
    private static final Duration TICK = Duration.ofMillis(5);
    private static final long CONNECT_RETRY_WALL_NANOS = 200_000_000L;
    private static final int MAX_PENDING_TCP_BYTES = 1 << 20;
    /**
     * Hundreds of vehicles send their telemetry in bursts into the one UDP socket; Linux's default buffer (about
     * 280 datagrams) overflows silently. The kernel caps this at net.core.rmem_max.
     */
    private static final int UDP_RECEIVE_BUFFER_BYTES = 8 << 20;

    private final EventLoop loop;
    private final MavControllerConfig config;
    private final Consumer<String> warnings;
    private final List<Drone> drones = new ArrayList<>();
    /** Per attached drone, what {@link #detach} must do. */
    private final Map<Drone, Runnable> detachers = new HashMap<>();
    private final ByteBuffer readBuffer = ByteBuffer.allocate(65536);
    private final EventLoop.IoSource io = this::poll;
    private long controllerDropped;

    private final Map<InetSocketAddress, Drone> udpBySource = new HashMap<>();
    private final Map<InetAddress, UdpPeer> udpAwaitingPort = new HashMap<>();
    /** Drones whose sender is unknown (MAVProxy in a VM or beside SITL), by the system id they must send. */
    private final Map<Integer, UdpPeer> udpAwaitingSystem = new HashMap<>();
    private final List<TcpPeer> tcpPeers = new ArrayList<>();

    private Selector selector;
    private DatagramChannel udp;
    private ScheduledFuture<?> ticks;
    /** While the selected keys are handled: the selector must not select again under them. */
    private boolean polling;

    /** @param warnings where what goes wrong without failing an order is said (a refused arm, a closed socket) */
    public MavController(EventLoop loop, MavControllerConfig config, Consumer<String> warnings) {
        this.loop = loop;
        this.config = config;
        this.warnings = warnings;
    }

    /** Starts ticking the drones on the loop. */
    public void start() {
        ticks = loop.every(TICK, this::tickAll);
    }

    /**
     * Binds the UDP socket and has the loop poll it (and the TCP connections to come): for vehicles outside the
     * JVM. The loop must be paced: sockets bring what real time brings.
     */
    public void openSockets() throws IOException {
        selector = Selector.open();
        udp = DatagramChannel.open();
        udp.configureBlocking(false);
        udp.setOption(StandardSocketOptions.SO_RCVBUF, UDP_RECEIVE_BUFFER_BYTES);
        try {
            udp.bind(config.udpBind());
        } catch (IOException e) {
            udp.close();
            throw new IOException("cannot bind the MAVLink UDP socket to " + config.udpBind() + ": " + e.getMessage(),
                    e);
        }
        udp.register(selector, SelectionKey.OP_READ);
        loop.addIo(io);
    }

    /** Where UDP vehicles must send their MAVLink; null without sockets. */
    public InetSocketAddress udpAddress() {
        if (udp == null) {
            return null;
        }
        try {
            return (InetSocketAddress) udp.getLocalAddress();
        } catch (IOException e) {
            throw new IllegalStateException("controller socket closed", e);
        }
    }

    /**
     * Adds a drone. UDP: its datagrams are recognised by source address (port 0: the first datagram from that
     * host fixes the port; {@link MavEndpoint.Udp#ANY_SENDER}: the first datagram from an unknown sender whose
     * MAVLink system id is the drone id). TCP: the controller connects, retrying until the configured connect
     * timeout.
     */
    public Drone attach(int droneId, MavEndpoint endpoint) {
        if (endpoint instanceof MavEndpoint.Memory memory) {
            return attachMemory(droneId, memory.link());
        }
        if (selector == null) {
            throw new IllegalStateException("a drone on " + endpoint + " needs the controller's sockets open");
        }
        boolean anySender = endpoint.equals(new MavEndpoint.Udp(MavEndpoint.Udp.ANY_SENDER));
        InetSocketAddress address = normalize(endpoint.address());
        Drone drone;
        if (endpoint instanceof MavEndpoint.Udp) {
            UdpPeer peer = new UdpPeer(address);
            drone = new Drone(droneId, loop, config, peer::send, true, warnings);
            peer.drone = drone;
            if (anySender) {
                udpAwaitingSystem.put(droneId, peer);
            } else if (address.getPort() == 0) {
                udpAwaitingPort.put(address.getAddress(), peer);
            } else {
                udpBySource.put(address, drone);
            }
            detachers.put(drone, () -> {
                udpAwaitingPort.values().remove(peer);
                udpAwaitingSystem.values().remove(peer);
                udpBySource.values().remove(drone);
            });
        } else {
            TcpPeer peer = new TcpPeer(address, System.nanoTime() + config.tcpConnectTimeout().toNanos());
            drone = new Drone(droneId, loop, config, peer::send, true, warnings);
            peer.drone = drone;
            tcpPeers.add(peer);
            peer.connect();
            detachers.put(drone, () -> {
                tcpPeers.remove(peer);
                peer.closeChannel();
            });
        }
        drones.add(drone);
        return drone;
    }

    private Drone attachMemory(int droneId, MemoryLink link) {
        Drone drone = new Drone(droneId, loop, config, link::sendToVehicle, false, warnings);
        link.controllerReceives(frame -> receive(drone, frame, frame.length));
        detachers.put(drone, () -> link.controllerReceives(frame -> { }));
        drones.add(drone);
        return drone;
    }

    /**
     * Stops talking to a drone, before its vehicle is shut down: its connection closes from this side, so the
     * vehicle going away is not reported as a lost link; its pending orders fail with LINK_LOST.
     */
    public void detach(Drone drone) {
        Runnable detacher = detachers.remove(drone);
        if (detacher == null) {
            return;
        }
        drones.remove(drone);
        detacher.run();
        drone.linkLost();
    }

    public List<Drone> drones() {
        return List.copyOf(drones);
    }

    public MavStats stats() {
        long received = 0;
        long sent = 0;
        long dropped = controllerDropped;
        for (Drone d : drones) {
            received += d.framesReceived();
            sent += d.framesSent();
            dropped += d.framesDropped();
        }
        return new MavStats(received, sent, dropped);
    }

    /** Stops the ticks, closes the sockets and fails every pending order with LINK_LOST. */
    @Override
    public void close() {
        if (ticks != null) {
            ticks.cancel(false);
        }
        loop.removeIo(io);
        for (TcpPeer p : tcpPeers) {
            p.closeChannel();
        }
        closeQuietly(udp);
        closeQuietly(selector);
        for (Drone d : List.copyOf(drones)) {
            d.linkLost();
        }
    }

    // ---------------------------------------------------------------- on the loop

    private void tickAll() {
        // by index, no copy: every 5 ms for every drone; only the experiment attaches or detaches, never a tick
        if (!tcpPeers.isEmpty()) {
            long now = System.nanoTime();
            for (int i = 0; i < tcpPeers.size(); i++) {
                tcpPeers.get(i).retryConnectIfDue(now);
            }
        }
        for (int i = 0; i < drones.size(); i++) {
            tick(drones.get(i));
        }
    }

    /** What the sockets hold, waiting at most {@code waitWallNanos} for it (the loop's next deadline). */
    private boolean poll(long waitWallNanos) throws IOException {
        if (waitWallNanos <= 0) {
            selector.selectNow();
        } else {
            selector.select(Math.max(1, (waitWallNanos + 999_999) / 1_000_000));
        }
        if (selector.selectedKeys().isEmpty()) {
            return false;
        }
        polling = true;
        try {
            for (SelectionKey key : selector.selectedKeys()) {
                if (!key.isValid()) {
                    continue;
                }
                if (key.channel() == udp) {
                    readUdp();
                } else {
                    ((TcpPeer) key.attachment()).ready(key);
                }
            }
        } finally {
            selector.selectedKeys().clear();
            polling = false;
        }
        return true;
    }

    private void readUdp() throws IOException {
        while (true) {
            readBuffer.clear();
            InetSocketAddress source = (InetSocketAddress) udp.receive(readBuffer);
            if (source == null) {
                return;
            }
            Drone drone = routeUdp(source, readBuffer.array(), readBuffer.position());
            if (drone == null) {
                controllerDropped++; // from nobody we know
                continue;
            }
            receive(drone, readBuffer.array(), readBuffer.position());
        }
    }

    private Drone routeUdp(InetSocketAddress source, byte[] datagram, int length) {
        Drone drone = udpBySource.get(source);
        if (drone == null) {
            UdpPeer awaiting = udpAwaitingPort.remove(source.getAddress());
            if (awaiting == null && !udpAwaitingSystem.isEmpty()) {
                awaiting = udpAwaitingSystem.remove(FrameSplitter.systemId(datagram, length));
            }
            if (awaiting != null) {
                awaiting.address = source;
                udpBySource.put(source, awaiting.drone);
                drone = awaiting.drone;
            }
        }
        return drone;
    }

    // One drone's failure must not stop the others. No lambda per call: this runs for every datagram.
    private void receive(Drone drone, byte[] data, int length) {
        try {
            drone.receive(data, 0, length);
        } catch (RuntimeException e) {
            failed(drone, e);
        }
    }

    private void tick(Drone drone) {
        try {
            drone.tick();
        } catch (RuntimeException e) {
            failed(drone, e);
        }
    }

    private void failed(Drone drone, RuntimeException e) {
        warnings.accept("drone " + drone.id() + ": " + e);
    }

    private static InetSocketAddress normalize(InetSocketAddress a) {
        if (a.getAddress() == null || a.getAddress().isAnyLocalAddress()) {
            return new InetSocketAddress(InetAddress.getLoopbackAddress(), a.getPort());
        }
        return a;
    }

    private static void closeQuietly(AutoCloseable c) {
        if (c == null) {
            return;
        }
        try {
            c.close();
        } catch (Exception ignored) {
            // closing: nothing left to do with it
        }
    }

    /** A drone on the shared UDP socket. */
    private final class UdpPeer {
        private InetSocketAddress address;
        private Drone drone;

        UdpPeer(InetSocketAddress address) {
            this.address = address;
        }

        void send(byte[] frame) {
            try {
                if (address.getPort() == 0 || udp.send(ByteBuffer.wrap(frame), address) == 0) {
                    controllerDropped++; // port unknown yet, or socket buffer full
                }
            } catch (IOException e) {
                controllerDropped++;
            }
        }
    }

    /** A drone reached by TCP: connects (again and again until its deadline), reads, writes what is pending. */
    private final class TcpPeer {
        private final InetSocketAddress address;
        private final long connectDeadlineWallNanos;
        private final TcpSendQueue pending = new TcpSendQueue(MAX_PENDING_TCP_BYTES);
        private Drone drone;
        private SocketChannel channel;
        private SelectionKey key;
        private long nextAttemptWallNanos = Long.MAX_VALUE;
        /** Between connect() and the end of the handshake: a failure then is "not listening yet", not a lost link. */
        private boolean connecting;

        TcpPeer(InetSocketAddress address, long connectDeadlineWallNanos) {
            this.address = address;
            this.connectDeadlineWallNanos = connectDeadlineWallNanos;
        }

        void connect() {
            nextAttemptWallNanos = Long.MAX_VALUE;
            try {
                channel = SocketChannel.open();
                channel.configureBlocking(false);
                channel.setOption(StandardSocketOptions.TCP_NODELAY, true);
                boolean connected = channel.connect(address);
                connecting = !connected;
                key = channel.register(selector, connected ? SelectionKey.OP_READ : SelectionKey.OP_CONNECT, this);
                if (connected) {
                    flush();
                }
            } catch (IOException e) {
                connectFailed(e);
            }
        }

        void retryConnectIfDue(long nowWall) {
            if (nowWall - nextAttemptWallNanos >= 0) {
                connect();
            }
        }

        private void connectFailed(IOException e) {
            closeChannel();
            long now = System.nanoTime();
            if (now - connectDeadlineWallNanos < 0) {
                nextAttemptWallNanos = now + CONNECT_RETRY_WALL_NANOS; // SITL may not listen yet
            } else {
                warnings.accept("drone " + drone.id() + ": cannot connect to " + address + ": " + e);
                drone.linkLost();
            }
        }

        void ready(SelectionKey k) {
            try {
                if (k.isConnectable()) {
                    channel.finishConnect();
                    connecting = false;
                    k.interestOps(SelectionKey.OP_READ);
                    flush();
                    return;
                }
                if (k.isReadable()) {
                    readBuffer.clear();
                    int n = channel.read(readBuffer);
                    if (n < 0) {
                        warn("closed the connection");
                        closeChannel();
                        drone.linkLost();
                        return;
                    }
                    receive(drone, readBuffer.array(), n);
                }
                if (k.isValid() && k.isWritable()) {
                    flush();
                }
            } catch (IOException e) {
                if (connecting) {
                    // the key may already be cancelled here, so its interest set cannot tell
                    connecting = false;
                    connectFailed(e);
                } else {
                    warn(e.toString());
                    closeChannel();
                    drone.linkLost();
                }
            }
        }

        /** Once the drone is detached, whatever its connection does is expected. */
        private void warn(String what) {
            if (detachers.containsKey(drone)) {
                warnings.accept("drone " + drone.id() + ": " + address + " " + what);
            }
        }

        void send(byte[] frame) {
            if (!pending.offer(frame)) {
                controllerDropped++;
                return;
            }
            if (channel != null && channel.isConnected()) {
                try {
                    flush();
                } catch (IOException e) {
                    controllerDropped++;
                }
            }
        }

        private void flush() throws IOException {
            pending.flush(channel, key);
        }

        void closeChannel() {
            closeQuietly(channel);
            if (key != null && selector.isOpen() && !polling) {
                try {
                    // a registered channel really closes only once its key leaves the selector (the next select,
                    // at once when not polling now)
                    selector.selectNow();
                } catch (IOException e) {
                    // the selector is going away with the run
                }
            }
            channel = null;
            key = null;
        }
    }
}
