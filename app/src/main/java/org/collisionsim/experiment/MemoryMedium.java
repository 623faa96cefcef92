package org.collisionsim.experiment;

import java.nio.ByteBuffer;
import java.util.List;
import java.util.Optional;
import java.util.function.Supplier;
import org.collisionsim.avoidance.BeaconExchange;
import org.collisionsim.avoidance.RadioFrame;
import org.collisionsim.clock.SimClock;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.link.ChannelReport;
import org.collisionsim.link.LinkModel;
import org.collisionsim.link.SharedChannel;
import org.collisionsim.api.Datagram;

/**
 * Every run's radio medium: each datagram is framed with {@link RadioFrame}, judged by the link model
 * ({@link BeaconExchange}) at the simulated instant it is sent, and waits in the receivers' inboxes; no socket,
 * no thread. With a {@link SharedChannel} link the datagrams go over that channel instead ({@link ChannelCarrier})
 * and reach the inboxes when the channel delivers them.
 */
final class MemoryMedium implements RadioMedium {

    private final BeaconExchange exchange;
    private final SimClock clock;
    /** The run's drones are 1 to this: the addressees a datagram may have. */
    private final int droneCount;
    /** Null for a per-beacon link model. */
    private final ChannelCarrier carrier;

    MemoryMedium(BeaconExchange exchange, SimClock clock, int droneCount) {
        this.exchange = exchange;
        this.clock = clock;
        this.droneCount = droneCount;
        this.carrier = exchange.link() instanceof SharedChannel c ? new ChannelCarrier(c, exchange) : null;
    }

    @Override
    public DroneRadio open(int droneId, Supplier<UtmPoint> position) {
        if (carrier != null) {
            carrier.join(droneId, position);
        }
        return new MemoryRadio((short) droneId, position);
    }

    @Override
    public LinkModel link() {
        return exchange.link();
    }

    @Override
    public BeaconExchange.Stats stats() {
        return exchange.stats();
    }

    @Override
    public ChannelReport channelReport() {
        return carrier == null ? exchange.report() : carrier.report();
    }

    private final class MemoryRadio implements DroneRadio {
        private final short droneId;
        private final Supplier<UtmPoint> position;
        private final ByteBuffer frame = ByteBuffer.allocate(RadioFrame.MAX_BYTES);
        private long sent;
        private boolean closed;

        MemoryRadio(short droneId, Supplier<UtmPoint> position) {
            this.droneId = droneId;
            this.position = position;
        }

        @Override
        public boolean send(ByteBuffer payload) {
            return put(RadioFrame.BROADCAST, payload);
        }

        @Override
        public boolean sendTo(int to, ByteBuffer payload) {
            if (to == droneId || to < 1 || to > droneCount) {
                throw new IllegalArgumentException("drone " + droneId + " cannot send to drone " + to
                        + " (the run's drones are 1 to " + droneCount + ")");
            }
            return put((short) to, payload);
        }

        private synchronized boolean put(short destinationId, ByteBuffer payload) {
            RadioFrame.requireFits(payload);
            if (closed) {
                return false;
            }
            if (carrier != null) {
                carrier.send(droneId, destinationId, payload, clock.nanos());
            } else {
                RadioFrame.encode(droneId, position.get(), destinationId, payload, frame);
                Optional<RadioFrame> onAir = RadioFrame.decode(frame);
                if (onAir.isPresent()) {
                    exchange.receive(onAir.get(), clock.nanos());
                } else {
                    exchange.countMalformed();
                }
            }
            sent++;
            return true;
        }

        @Override
        public List<Datagram> receive() {
            if (carrier != null) {
                carrier.catchUp(clock.nanos());
            }
            return exchange.take(droneId);
        }

        @Override
        public synchronized long sent() {
            return sent;
        }

        @Override
        public synchronized void close() {
            if (!closed && carrier != null) {
                carrier.leave();
            }
            closed = true;
        }
    }
}
