package org.collisionsim.experiment;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.PriorityQueue;
import java.util.SplittableRandom;
import java.util.function.Supplier;
import org.collisionsim.avoidance.BeaconExchange;
import org.collisionsim.avoidance.RadioFrame;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.link.AirtimeMeter;
import org.collisionsim.link.Channel;
import org.collisionsim.link.ChannelCounters;
import org.collisionsim.link.ChannelReport;
import org.collisionsim.link.DeliveryTally;
import org.collisionsim.link.Reception;
import org.collisionsim.link.SharedChannel;
import org.collisionsim.api.Datagram;

/**
 * Carries the radios' datagrams over a {@link SharedChannel} for the in-memory medium: each drone is a node of the
 * channel; a datagram goes on the air at its send time; what the channel received by the time any radio next
 * sends or looks at its inbox is put in the receivers' inboxes, stamped with the channel's reception time. So the
 * channel advances in lockstep with the run's clock, only at instants the run already has, and adds no event of
 * its own to the loop; the same run gives the same receptions.
 *
 * <p>The channel opens at the first send, with the drones whose radios are open by then (all of them: a run opens
 * every radio before the test), and closes with the last radio.
 */
final class ChannelCarrier {

    /**
     * A protocol's timer and its host's network stack hand a frame to the radio a random fraction of a millisecond
     * late (0 .. 1 ms, uniform). Without it the drones of a virtual-time run, whose timers start at the same
     * nanosecond, would send every beacon at the same instant and collide every time on any carrier-sense
     * channel (docs/link.md, "Synchronised beacons").
     */
    private static final long HOST_JITTER_NANOS = 1_000_000;
    private static final Comparator<HandOff> BY_TIME =
            Comparator.comparingLong(HandOff::atNanos).thenComparingLong(HandOff::frameId);

    /** A frame still unheard this long after it was sent will not be (ns-3 drops queued frames after 0.5 s). */
    private static final long KEEP_NANOS = 2_000_000_000L;

    private final SharedChannel link;
    private final BeaconExchange exchange;
    private final List<Integer> droneIds = new ArrayList<>();
    private final List<Supplier<UtmPoint>> positions = new ArrayList<>();
    private final Map<Integer, Integer> nodeOf = new HashMap<>();
    private final Map<Long, Frame> onAir = new HashMap<>();
    private final ArrayDeque<Frame> bySendTime = new ArrayDeque<>();
    private final PriorityQueue<HandOff> handOffs = new PriorityQueue<>(BY_TIME);
    private Channel channel;
    private SplittableRandom jitter;
    /** Where each drone was placed last (null: no fix yet). */
    private UtmPoint[] placed;
    private final DeliveryTally tally = new DeliveryTally();
    private final AirtimeMeter airtime = new AirtimeMeter();
    private long nextFrameId;
    private long placedNanos = -1;
    private int open;
    private List<ChannelCounters> lastCounters = List.of();

    ChannelCarrier(SharedChannel link, BeaconExchange exchange) {
        this.link = link;
        this.exchange = exchange;
    }

    synchronized void join(int droneId, Supplier<UtmPoint> position) {
        if (channel != null) {
            throw new IllegalStateException("drone " + droneId + " joined " + link.spec() + " after its first frame");
        }
        nodeOf.put(droneId, droneIds.size());
        droneIds.add(droneId);
        positions.add(position);
        open++;
    }

    /**
     * Drone {@code droneId} puts {@code payload} on the air at {@code nowNanos}, for every drone or for
     * {@code destinationId} alone (the others hear it on the channel, and drop it); its frame reaches the channel
     * later.
     */
    synchronized void send(int droneId, short destinationId, ByteBuffer payload, long nowNanos) {
        if (channel == null) {
            open();
        }
        byte[] bytes = new byte[payload.remaining()];
        payload.duplicate().get(bytes);
        Frame f = new Frame(nextFrameId++, droneId, destinationId, bytes, nowNanos, new int[droneIds.size()]);
        onAir.put(f.id(), f);
        bySendTime.addLast(f);
        exchange.carried(destinationId == RadioFrame.BROADCAST ? droneIds.size() - 1 : 1);
        handOffs.add(new HandOff(nowNanos + jitter.nextLong(HOST_JITTER_NANOS + 1), f.id(), nodeOf.get(droneId),
                bytes.length));
        catchUp(nowNanos);
    }

    /**
     * Brings the channel to {@code nowNanos}, handing it every frame due by then at its own instant, so that a
     * radio looking at its inbox finds what arrived by now.
     */
    synchronized void catchUp(long nowNanos) {
        if (open == 0) {
            return; // every radio closed: the run is over
        }
        if (channel == null) {
            open();
        }
        while (!handOffs.isEmpty() && handOffs.peek().atNanos() <= nowNanos) {
            HandOff h = handOffs.poll();
            runTo(h.atNanos());
            tallyAttempts(h);
            airtime.frame(h.atNanos(), h.sizeBytes(), link.rateMbps());
            channel.transmit(h.node(), h.frameId(), h.sizeBytes());
        }
        runTo(nowNanos);
        while (!bySendTime.isEmpty() && bySendTime.peekFirst().sentNanos() < nowNanos - KEEP_NANOS) {
            onAir.remove(bySendTime.removeFirst().id());
        }
    }

    /** Advances the channel, delivers what it received, and places every drone where it is now. */
    private void runTo(long atNanos) {
        for (Reception r : channel.advance(atNanos)) {
            Frame f = onAir.get(r.frameId());
            if (f != null) {
                if (f.bins()[r.receiver()] >= 0) {
                    tally.delivered(f.bins()[r.receiver()], r.atNanos() - f.sentNanos());
                }
                int receiver = droneIds.get(r.receiver());
                if (f.destinationId() == RadioFrame.BROADCAST || f.destinationId() == receiver) {
                    exchange.deliver(receiver, new Datagram(f.senderId(), r.atNanos(), ByteBuffer.wrap(f.payload())));
                }
            }
        }
        if (atNanos != placedNanos) {
            placedNanos = atNanos;
            for (int node = 0; node < positions.size(); node++) {
                UtmPoint p = positions.get(node).get();
                placed[node] = p;
                if (p != null) { // before its first fix a drone is nowhere: it neither hears nor is heard
                    channel.place(node, p.eastingM(), p.northingM(), p.altM());
                }
            }
        }
    }

    /** Every other placed drone could receive the frame: counted by its distance from the sender now. */
    private void tallyAttempts(HandOff h) {
        Frame f = onAir.get(h.frameId());
        UtmPoint from = placed[h.node()];
        for (int node = 0; node < f.bins().length; node++) {
            UtmPoint to = placed[node];
            f.bins()[node] = node == h.node() || from == null || to == null ? -1
                    : tally.attempt(Math.hypot(from.horizontalDistanceM(to), to.altM() - from.altM()));
        }
    }

    /** One radio fewer; with the last, the channel closes. */
    synchronized void leave() {
        if (--open == 0 && channel != null) {
            lastCounters = channel.counters();
            channel.close();
        }
    }

    /** What the channel did so far (after it closed, what it did until then), per drone by id. */
    synchronized ChannelReport report() {
        List<ChannelCounters> c = channel == null ? List.of() : open > 0 ? channel.counters() : lastCounters;
        List<ChannelCounters> perDrone = c.stream().map(n -> new ChannelCounters(droneIds.get(n.node()), n.sent(),
                n.received(), n.lostByPropagation(), n.lostByCollision(), n.deferred())).toList();
        return new ChannelReport(true, perDrone, tally.bins(), 0, tally.latency(), airtime.meanLoad(),
                airtime.peakLoad());
    }

    private void open() {
        placed = new UtmPoint[droneIds.size()];
        jitter = new SplittableRandom(exchange.drawSeed());
        try {
            channel = link.open(droneIds.size(), exchange.drawSeed());
        } catch (IOException e) {
            throw new UncheckedIOException("--link " + link.spec() + ": " + e.getMessage(), e);
        }
    }

    /** {@code bins}: per node, the distance bin of its possible reception (−1: none), filled at the hand-off. */
    private record Frame(long id, int senderId, short destinationId, byte[] payload, long sentNanos, int[] bins) {
    }

    /** When a frame reaches the channel's MAC, after its host's delay. */
    private record HandOff(long atNanos, long frameId, int node, int sizeBytes) {
    }
}
