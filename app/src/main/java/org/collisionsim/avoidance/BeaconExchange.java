package org.collisionsim.avoidance;

import org.collisionsim.link.AirtimeMeter;
import org.collisionsim.link.ChannelCounters;
import org.collisionsim.link.ChannelReport;
import org.collisionsim.link.DeliveryTally;
import org.collisionsim.link.LinkModel;
import org.collisionsim.api.Datagram;

import java.nio.ByteBuffer;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.random.RandomGenerator;

/**
 * The radio medium's core: simulated broadcast of the drones' datagrams (the beacons of SPEC §2, whatever a
 * protocol puts in them). For each frame, at the simulated instant it is sent, it decides per receiver with the
 * {@link LinkModel} on the sender → receiver 3D distance whether it arrives, and queues it for every receiver it
 * reaches until that receiver's radio takes it. A drone's position is the one its latest positioned frame carried,
 * so a drone can receive once it has sent a frame with a position.
 *
 * <p>Made for a thousand drones at 5 Hz: receivers sit in a grid of cells as wide as the link's maximum range,
 * so only the 3 × 3 cells around the sender are looked at; the drones farther away are counted as lost without a
 * distance check (nor binned by distance in the {@link #report}). A frame's payload is shared by its receivers, so a
 * decision allocates one small record. An inbox
 * no radio empties keeps only its newest {@link #INBOX_LIMIT} datagrams. Synchronized, though a run feeds and
 * empties it on its event loop's thread only.
 */
public final class BeaconExchange {

    /**
     * Counters since start: frames received (sent by drones), link decisions taken (one per sender × other known
     * drone), delivered, lost by the link model, malformed frames the medium could not decode, datagrams dropped
     * from full inboxes, and foreign datagrams: kept for the results' format, always 0 as every sender is one of
     * the run's own radios.
     */
    public record Stats(long beacons, long decisions, long delivered, long lostByModel, long malformed,
                        long overflowed, long foreign) {
    }

    /** Datagrams an inbox holds: a minute of beacons from 80 neighbours at 5 Hz... a protocol that never reads. */
    public static final int INBOX_LIMIT = 4096;

    private static final int NO_CELL = Integer.MIN_VALUE;

    private final LinkModel link;
    private final RandomGenerator rng;
    private final double cellM;

    private final Map<Integer, Node> byId = new HashMap<>();
    private Node[] nodes = new Node[16];
    private int nodeCount;
    private int positionedCount;
    private final Map<Long, Cell> cells = new HashMap<>();
    private final Cell everyone = new Cell();

    private long beacons;
    private long decisions;
    private long delivered;
    private long lostByModel;
    private long malformed;
    private long overflowed;
    private long foreign;
    /** Every frame sent, positioned or not: each was a possible reception for every drone with a fix then. */
    private long broadcasts;
    private final DeliveryTally tally = new DeliveryTally();
    private final AirtimeMeter airtime = new AirtimeMeter();

    public BeaconExchange(LinkModel link, RandomGenerator rng) {
        this.link = link;
        this.rng = rng;
        this.cellM = link.maxRangeM();
    }

    public LinkModel link() {
        return link;
    }

    /** Broadcasts one frame a drone sent at the simulated instant {@code nowNanos}. */
    public synchronized void receive(RadioFrame frame, long nowNanos) {
        beacons++;
        airtime.frame(nowNanos, frame.payload().length, link.rateMbps());
        Node sender = node(frame.senderId());
        sender.sent++;
        if (frame.positioned()) {
            place(sender, frame.x(), frame.y(), frame.z());
        }
        int others = sender.positioned ? positionedCount - 1 : positionedCount;
        if (frame.destinationId() != RadioFrame.BROADCAST) {
            unicast(sender, frame, nowNanos);
            return;
        }
        broadcasts++;
        sender.ownBroadcasts++;
        decisions += others;
        if (!sender.positioned) {
            lostByModel += others; // no position yet: nobody can be judged in range
            return;
        }
        int arrived = 0;
        int judged = 0;
        Datagram datagram = new Datagram(frame.senderId(), nowNanos, ByteBuffer.wrap(frame.payload()));
        if (Double.isInfinite(cellM)) {
            arrived = offer(everyone, sender, datagram);
            judged = everyone.size - 1;
        } else {
            for (int dx = -1; dx <= 1; dx++) {
                for (int dy = -1; dy <= 1; dy++) {
                    Cell c = cells.get(cellKey(sender.cx + dx, sender.cy + dy));
                    if (c != null) {
                        arrived += offer(c, sender, datagram);
                        judged += c.size;
                    }
                }
            }
            judged--; // the sender's own cell holds the sender
        }
        tally.beyondRange(others - judged);
        delivered += arrived;
        lostByModel += others - arrived;
    }

    /** A frame for one drone: its reception alone is judged (one draw), as it would be among a broadcast's. */
    private void unicast(Node sender, RadioFrame frame, long nowNanos) {
        Node r = byId.get((int) frame.destinationId());
        if (r == null || !r.positioned || r == sender) {
            return; // the addressee has not been on the air with a fix yet: nobody to judge
        }
        decisions++;
        r.unicastsJudged++;
        if (!sender.positioned) {
            lostByModel++;
            return;
        }
        if (reaches(sender, r)) {
            enqueue(r, new Datagram(frame.senderId(), nowNanos, ByteBuffer.wrap(frame.payload())));
            r.received++;
            delivered++;
        } else {
            lostByModel++;
        }
    }

    /** Counts a frame the medium could not decode. */
    public synchronized void countMalformed() {
        malformed++;
    }

    /** Counts a datagram from a sender outside the run; the in-memory medium never calls it. */
    public synchronized void countForeign() {
        foreign++;
    }

    /**
     * Counts a frame handed to a {@link org.collisionsim.link.SharedChannel} instead of judged here: each of its
     * {@code others} receivers counts as lost until the channel {@link #deliver}s it there.
     */
    public synchronized void carried(int others) {
        beacons++;
        decisions += others;
        lostByModel += others;
    }

    /** A datagram a shared channel delivered to {@code receiverId}, to its inbox. */
    public synchronized void deliver(int receiverId, Datagram datagram) {
        enqueue(node((short) receiverId), datagram);
        delivered++;
        lostByModel--;
    }

    /** A seed for a medium model's own draws, from this exchange's generator: the run's seed fixes it. */
    public synchronized long drawSeed() {
        return rng.nextLong();
    }

    /** Every datagram that reached {@code receiverId} since the previous call, oldest first. */
    public synchronized List<Datagram> take(int receiverId) {
        Node r = byId.get(receiverId);
        if (r == null || r.inbox.isEmpty()) {
            return List.of();
        }
        List<Datagram> out = new ArrayList<>(r.inbox);
        r.inbox.clear();
        return out;
    }

    public synchronized Stats stats() {
        return new Stats(beacons, decisions, delivered, lostByModel, malformed, overflowed, foreign);
    }

    /**
     * What the per-beacon link did so far, drone by drone (ordered by id): a reception it did not deliver is lost
     * by propagation, and arrives in the instant it was sent (latency 0).
     */
    public synchronized ChannelReport report() {
        List<ChannelCounters> perDrone = new ArrayList<>();
        byId.entrySet().stream().sorted(Map.Entry.comparingByKey()).forEach(e -> {
            Node n = e.getValue();
            long possible = n.positioned ? broadcasts - n.broadcastsAtFix - n.ownBroadcastsSinceFix() : 0;
            possible += n.unicastsJudged;
            perDrone.add(new ChannelCounters(e.getKey(), n.sent, n.received, possible - n.received, 0, 0));
        });
        return new ChannelReport(false, perDrone, tally.bins(), tally.beyondRange(), tally.latency(),
                airtime.meanLoad(), airtime.peakLoad());
    }

    private int offer(Cell cell, Node sender, Datagram datagram) {
        int arrived = 0;
        for (int i = 0; i < cell.size; i++) {
            Node r = nodes[cell.slots[i]];
            if (r == sender) {
                continue;
            }
            if (reaches(sender, r)) {
                enqueue(r, datagram);
                r.received++;
                arrived++;
            }
        }
        return arrived;
    }

    /** The link model's draw for one reception, on the 3D distance between the two, tallied by that distance. */
    private boolean reaches(Node sender, Node r) {
        double dx = r.x - sender.x;
        double dy = r.y - sender.y;
        double dz = r.z - sender.z;
        double d = Math.sqrt(dx * dx + dy * dy + dz * dz);
        int bin = tally.attempt(d);
        boolean arrives = link.delivered(d, rng);
        if (arrives) {
            tally.delivered(bin, 0); // a per-beacon model delivers in the instant of sending
        }
        return arrives;
    }

    private void enqueue(Node r, Datagram datagram) {
        if (r.inbox.size() == INBOX_LIMIT) {
            r.inbox.removeFirst();
            overflowed++;
        }
        r.inbox.addLast(datagram);
    }

    private Node node(short droneId) {
        Node n = byId.get((int) droneId);
        if (n == null) {
            n = new Node(nodeCount);
            if (nodeCount == nodes.length) {
                nodes = Arrays.copyOf(nodes, nodeCount * 2);
            }
            nodes[nodeCount++] = n;
            byId.put((int) droneId, n);
        }
        return n;
    }

    private void place(Node n, double x, double y, double z) {
        n.x = x;
        n.y = y;
        n.z = z;
        if (!n.positioned) {
            n.positioned = true;
            n.broadcastsAtFix = broadcasts;
            n.ownBroadcastsAtFix = n.ownBroadcasts;
            positionedCount++;
            if (Double.isInfinite(cellM)) {
                everyone.add(n.slot);
            }
        }
        if (Double.isInfinite(cellM)) {
            return;
        }
        int cx = (int) Math.floor(x / cellM);
        int cy = (int) Math.floor(y / cellM);
        if (cx == n.cx && cy == n.cy) {
            return;
        }
        if (n.cx != NO_CELL) {
            long old = cellKey(n.cx, n.cy);
            Cell c = cells.get(old);
            c.remove(n.slot);
            if (c.size == 0) {
                cells.remove(old);
            }
        }
        n.cx = cx;
        n.cy = cy;
        cells.computeIfAbsent(cellKey(cx, cy), k -> new Cell()).add(n.slot);
    }

    private static long cellKey(int cx, int cy) {
        return ((long) cx << 32) | (cy & 0xffffffffL);
    }

    /** One drone as sender and receiver. */
    private static final class Node {
        final int slot;
        boolean positioned;
        double x;
        double y;
        double z;
        int cx = NO_CELL;
        int cy = NO_CELL;
        final ArrayDeque<Datagram> inbox = new ArrayDeque<>();
        long sent;
        long received;
        long ownBroadcasts;
        long broadcastsAtFix;
        long ownBroadcastsAtFix;
        long unicastsJudged;

        Node(int slot) {
            this.slot = slot;
        }

        long ownBroadcastsSinceFix() {
            return ownBroadcasts - ownBroadcastsAtFix;
        }
    }

    /** The slots of the drones in one grid cell (unordered). */
    private static final class Cell {
        int[] slots = new int[8];
        int size;

        void add(int slot) {
            if (size == slots.length) {
                slots = Arrays.copyOf(slots, size * 2);
            }
            slots[size++] = slot;
        }

        void remove(int slot) {
            for (int i = 0; i < size; i++) {
                if (slots[i] == slot) {
                    slots[i] = slots[--size];
                    return;
                }
            }
        }
    }
}
