package org.collisionsim.avoidance;

import org.collisionsim.clock.SimScheduler;
import org.collisionsim.geo.UtmPoint;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.InetSocketAddress;
import java.net.StandardSocketOptions;
import java.nio.ByteBuffer;
import java.nio.channels.ClosedChannelException;
import java.nio.channels.DatagramChannel;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ScheduledFuture;
import java.util.function.Consumer;
import java.util.function.Supplier;

/**
 * The Broker (SPEC §2): one UDP socket where every drone's Beaconing sends, one receive thread that decodes and
 * feeds the {@link BeaconExchange}, and a periodic {@link CollisionCheck} on the drones' current positions.
 * A datagram that does not decode is counted and skipped; it never stops or slows the others.
 */
public final class Broker implements AutoCloseable {

    private final DatagramChannel channel;
    private final BeaconExchange exchange;
    private final SimScheduler scheduler;
    private final Thread receiver;
    private final ScheduledFuture<?> collisionTask;

    private Broker(DatagramChannel channel, BeaconExchange exchange, SimScheduler scheduler,
                   ScheduledFuture<?> collisionTask) {
        this.channel = channel;
        this.exchange = exchange;
        this.scheduler = scheduler;
        this.collisionTask = collisionTask;
        this.receiver = new Thread(this::receiveLoop, "broker-receive");
        this.receiver.setDaemon(true);
    }

    /**
     * Binds {@code address} (port 0 for an ephemeral one), starts receiving, and every {@code checkPeriod} checks
     * the positions from {@code positions}, calling {@code onCollision} (on the scheduler's thread) with the pairs in
     * collision whenever there are any.
     */
    public static Broker start(InetSocketAddress address, BeaconExchange exchange, SimScheduler scheduler,
                               Duration checkPeriod, CollisionCheck check, Supplier<Map<Integer, UtmPoint>> positions,
                               Consumer<List<CollisionCheck.Collision>> onCollision) throws IOException {
        DatagramChannel channel = DatagramChannel.open();
        try {
            // Room for a burst of a thousand drones' beacons (the OS may cap it lower).
            channel.setOption(StandardSocketOptions.SO_RCVBUF, 4 << 20);
            channel.bind(address);
        } catch (IOException e) {
            channel.close();
            throw new IOException("broker cannot bind " + address + ": " + e.getMessage(), e);
        }
        ScheduledFuture<?> task = scheduler.every(checkPeriod, () -> {
            List<CollisionCheck.Collision> found = check.check(positions.get(), scheduler.clock().nanos());
            if (!found.isEmpty()) {
                onCollision.accept(found);
            }
        });
        Broker broker = new Broker(channel, exchange, scheduler, task);
        broker.receiver.start();
        return broker;
    }

    /** With the address, check period and thresholds of {@code config}. */
    public static Broker start(ProtocolConfig config, BeaconExchange exchange, SimScheduler scheduler,
                               CollisionCheck check, Supplier<Map<Integer, UtmPoint>> positions,
                               Consumer<List<CollisionCheck.Collision>> onCollision) throws IOException {
        return start(config.brokerAddress(), exchange, scheduler, config.collisionCheckPeriod(), check, positions,
                onCollision);
    }

    /** Where the Beaconings must send (the bound port when started on port 0). */
    public InetSocketAddress address() {
        try {
            return (InetSocketAddress) channel.getLocalAddress();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    public BeaconExchange exchange() {
        return exchange;
    }

    /** The receive thread, e.g. to measure its CPU time. */
    public long receiveThreadId() {
        return receiver.getId();
    }

    private void receiveLoop() {
        // One byte more than the largest beacon, so an oversized datagram shows up as trailing bytes.
        ByteBuffer buffer = ByteBuffer.allocateDirect(BeaconCodec.MAX_BYTES + 1);
        while (true) {
            buffer.clear();
            try {
                channel.receive(buffer);
            } catch (ClosedChannelException e) {
                return;
            } catch (IOException e) {
                System.err.println("warning: broker receive failed: " + e.getMessage());
                continue;
            }
            buffer.flip();
            Optional<Beacon> beacon = BeaconCodec.decode(buffer);
            if (beacon.isPresent()) {
                exchange.receive(beacon.get(), scheduler.clock().nanos());
            } else {
                exchange.countMalformed();
            }
        }
    }

    /** Stops the collision check, then the socket (which ends the receive thread). */
    @Override
    public void close() throws IOException {
        collisionTask.cancel(false);
        channel.close();
        try {
            receiver.join(2000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
