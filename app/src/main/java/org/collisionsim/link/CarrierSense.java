package org.collisionsim.link;

import org.collisionsim.geo.Grid;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.PriorityQueue;
import java.util.SplittableRandom;

/**
 * An 802.11a channel shared by broadcasting nodes, as the DCF runs it without acknowledgements: a frame takes its
 * airtime ({@link Airtime}); a node senses the channel busy while any node within the sensing range transmits;
 * a frame that finds it busy (or a backoff running) waits until it has been idle for DIFS and then for a backoff
 * of 0..CWmin slots, frozen while the channel is busy; after each transmission the node draws a new backoff (the
 * post-backoff). At a receiver, two frames that overlap are both lost, as is any frame that arrives while it
 * transmits (no capture); a frame alone is decoded or not by the {@link Propagation}.
 *
 * <p>A discrete-event model of its own, driven by the caller's times: {@link #advance} runs its events up to the
 * given instant. Leaves out: capture, the propagation delay (under 4.5 µs within the sensing range, half a slot),
 * movement during a frame, hidden-terminal effects beyond the binary sensing range, and queue limits.
 */
public final class CarrierSense implements Channel {

    private static final Comparator<Event> ORDER = Comparator.comparingLong(Event::atNanos)
            // a frame that ends frees the channel before one that starts at the same instant looks at it
            .thenComparing(e -> e.start() != null).thenComparingLong(Event::seq);

    private final Propagation propagation;
    private final int rateMbps;
    private final SplittableRandom rng;
    private final double rangeM;
    private final Station[] stations;
    private final Grid grid;
    private final PriorityQueue<Event> events = new PriorityQueue<>(ORDER);
    private final List<Reception> receptions = new ArrayList<>();
    private long nowNanos;
    private long seq;
    private long finishedFrames;

    public CarrierSense(int nodes, Propagation propagation, int rateMbps, long seed) {
        this.propagation = propagation;
        this.rateMbps = rateMbps;
        this.rng = new SplittableRandom(seed);
        this.rangeM = propagation.senseRangeM();
        this.stations = new Station[nodes];
        for (int i = 0; i < nodes; i++) {
            stations[i] = new Station(i);
        }
        this.grid = new Grid(nodes, rangeM);
    }

    @Override
    public void place(int node, double xM, double yM, double zM) {
        Station s = stations[node];
        s.x = xM;
        s.y = yM;
        s.z = zM;
        s.placed = true;
        grid.move(node, xM, yM);
    }

    @Override
    public void transmit(int node, long frameId, int sizeBytes) {
        Station s = stations[node];
        boolean first = s.queue.isEmpty() && !s.transmitting;
        s.queue.add(new Frame(frameId, sizeBytes));
        // a busy channel froze the backoff at what was left; an idle one is still counting it down
        int left = s.busy == 0 ? remainingSlots(s, nowNanos) : Math.max(0, s.backoffSlots);
        if (first && sensesIdle(s) && nowNanos - s.idleSinceNanos >= Airtime.DIFS_NS && left == 0) {
            start(s, nowNanos);
            return;
        }
        s.deferred++;
        if (first) {
            if (left == 0) {
                s.backoffSlots = drawBackoff(); // none pending: a frame that must wait always backs off
            }
            plan(s);
        }
    }

    @Override
    public List<Reception> advance(long nowNanos) {
        if (nowNanos < this.nowNanos) {
            throw new IllegalArgumentException("time goes backwards: " + nowNanos + " < " + this.nowNanos);
        }
        while (!events.isEmpty() && events.peek().atNanos() <= nowNanos) {
            Event e = events.poll();
            this.nowNanos = e.atNanos();
            if (e.start() != null) {
                if (e.start().plan == e) {
                    start(e.start(), e.atNanos());
                }
            } else {
                end(e.end(), e.atNanos());
            }
        }
        this.nowNanos = nowNanos;
        List<Reception> out = List.copyOf(receptions);
        receptions.clear();
        return out;
    }

    @Override
    public List<ChannelCounters> counters() {
        List<ChannelCounters> out = new ArrayList<>(stations.length);
        for (Station s : stations) {
            // every finished frame of another node was received, collided here, or never made it (too far, or lost)
            long heardOf = finishedFrames - s.finishedSent;
            out.add(new ChannelCounters(s.index, s.sent, s.received, heardOf - s.received - s.collided, s.collided,
                    s.deferred));
        }
        return out;
    }

    @Override
    public void close() {
        events.clear();
    }

    private void start(Station s, long atNanos) {
        Frame f = s.queue.poll();
        s.plan = null;
        s.backoffSlots = -1;
        s.transmitting = true;
        s.sent++;
        Transmission tx = new Transmission(s, f.id(), atNanos + Airtime.frameNs(f.sizeBytes(), rateMbps));
        for (Incoming in : s.incoming) {
            in.tx().collided[in.slot()] = true; // half-duplex: it cannot hear while it sends
        }
        busy(s, atNanos);
        if (s.placed) {
            grid.near(s.x, s.y, i -> reach(tx, stations[i], atNanos));
        }
        events.add(new Event(tx.endNanos, seq++, null, tx));
    }

    private void reach(Transmission tx, Station r, long atNanos) {
        Station s = tx.sender;
        if (r == s) {
            return;
        }
        double dx = r.x - s.x;
        double dy = r.y - s.y;
        double dz = r.z - s.z;
        double d = Math.sqrt(dx * dx + dy * dy + dz * dz);
        if (d > rangeM) {
            return;
        }
        int slot = tx.add(r, d);
        if (r.transmitting || !r.incoming.isEmpty()) {
            tx.collided[slot] = true;
            for (Incoming in : r.incoming) {
                in.tx().collided[in.slot()] = true;
            }
        }
        r.incoming.add(new Incoming(tx, slot));
        busy(r, atNanos);
    }

    private void end(Transmission tx, long atNanos) {
        Station s = tx.sender;
        s.transmitting = false;
        s.finishedSent++;
        finishedFrames++;
        s.backoffSlots = drawBackoff(); // the post-backoff: the next frame waits for it too
        idle(s, atNanos);
        for (int i = 0; i < tx.size; i++) {
            Station r = tx.receivers[i];
            r.incoming.removeIf(in -> in.tx() == tx);
            if (tx.collided[i]) {
                r.collided++;
            } else if (propagation.decoded(tx.distancesM[i], rng)) {
                r.received++;
                receptions.add(new Reception(r.index, tx.frameId, atNanos, propagation.powerDbm(tx.distancesM[i]),
                        propagation.snrDb(tx.distancesM[i])));
            }
            idle(r, atNanos);
        }
    }

    /** A frame that began less than a CCA time ago is not sensed yet: two nodes starting at once collide. */
    private boolean sensesIdle(Station s) {
        return s.busy == 0 || nowNanos - s.busySinceNanos < Airtime.CCA_NS;
    }

    /** One more frame on the air around {@code s}: its backoff freezes, a start planned later is off. */
    private void busy(Station s, long atNanos) {
        if (s.busy++ > 0) {
            return;
        }
        s.busySinceNanos = atNanos;
        if (s.backoffSlots > 0) {
            s.backoffSlots = remainingSlots(s, atNanos);
        }
        // a start planned for this very instant goes ahead: both nodes chose the same slot and collide
        if (s.plan != null && s.plan.atNanos() > atNanos) {
            s.plan = null;
        }
    }

    private void idle(Station s, long atNanos) {
        if (--s.busy == 0) {
            s.idleSinceNanos = atNanos;
            plan(s);
        }
    }

    /** Schedules the next start of {@code s}: DIFS after the channel went idle, then its backoff slots. */
    private void plan(Station s) {
        if (s.queue.isEmpty() || s.transmitting || s.busy > 0) {
            return;
        }
        long at = Math.max(nowNanos,
                s.idleSinceNanos + Airtime.DIFS_NS + Math.max(0, s.backoffSlots) * Airtime.SLOT_NS);
        s.plan = new Event(at, seq++, s, null);
        events.add(s.plan);
    }

    /** Backoff slots left at {@code atNanos} while the channel has been idle since {@code s.idleSinceNanos}. */
    private static int remainingSlots(Station s, long atNanos) {
        if (s.backoffSlots <= 0) {
            return 0;
        }
        long countingNanos = atNanos - s.idleSinceNanos - Airtime.DIFS_NS;
        return countingNanos <= 0 ? s.backoffSlots
                : (int) Math.max(0, s.backoffSlots - countingNanos / Airtime.SLOT_NS);
    }

    private int drawBackoff() {
        return rng.nextInt(Airtime.CW_MIN_SLOTS + 1);
    }

    private record Frame(long id, int sizeBytes) {
    }

    /** A planned start ({@code start} set) or the end of a transmission ({@code end} set). */
    private record Event(long atNanos, long seq, Station start, Transmission end) {
    }

    private record Incoming(Transmission tx, int slot) {
    }

    /** One node: where it is, its queue, its view of the channel, its counters. */
    private static final class Station {
        final int index;
        double x;
        double y;
        double z;
        boolean placed;
        final ArrayDeque<Frame> queue = new ArrayDeque<>();
        final List<Incoming> incoming = new ArrayList<>(2);
        boolean transmitting;
        /** Frames on the air that it senses, its own included. */
        int busy;
        long idleSinceNanos = Long.MIN_VALUE / 2;
        long busySinceNanos;
        /** Slots left to count down once idle for DIFS; −1 when no backoff is pending. */
        int backoffSlots = -1;
        Event plan;
        long sent;
        long finishedSent;
        long received;
        long collided;
        long deferred;

        Station(int index) {
            this.index = index;
        }
    }

    /** A frame on the air and the nodes within sensing range when it started. */
    private static final class Transmission {
        final Station sender;
        final long frameId;
        final long endNanos;
        Station[] receivers = new Station[4];
        double[] distancesM = new double[4];
        boolean[] collided = new boolean[4];
        int size;

        Transmission(Station sender, long frameId, long endNanos) {
            this.sender = sender;
            this.frameId = frameId;
            this.endNanos = endNanos;
        }

        int add(Station r, double distanceM) {
            if (size == receivers.length) {
                receivers = Arrays.copyOf(receivers, size * 2);
                distancesM = Arrays.copyOf(distancesM, size * 2);
                collided = Arrays.copyOf(collided, size * 2);
            }
            receivers[size] = r;
            distancesM[size] = distanceM;
            return size++;
        }
    }
}
