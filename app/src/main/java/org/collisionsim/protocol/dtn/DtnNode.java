package org.collisionsim.protocol.dtn;

import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import org.collisionsim.api.Datagram;

/**
 * One drone's DTN node, pure and driven by the caller's clock (no thread, no timer of its own): the store, the
 * neighbours, the anti-entropy exchange and the bookkeeping, shared by both routers.
 *
 * <p>The exchange is Vahdat and Becker's anti-entropy session ("Epidemic Routing for Partially-Connected Ad Hoc
 * Networks", 2000, §3), made robust to a lossy radio and cheap in steady contact:
 *
 * <ol>
 *   <li>every hello period each drone broadcasts a hello with its summary vector's digest ({@link Wire});</li>
 *   <li>a drone that carries messages and whose model of a neighbour's vector is missing or contradicted by its
 *       hello asks for the vector (at most once a hello period), and gets it in parts ({@link Neighbour});</li>
 *   <li>knowing what the neighbour has, it sends it, to it alone ({@code Radio.sendTo}), what the router says of
 *       the messages it lacks ({@link Router}), its own destination's first, at most {@code messagesPerTick} a
 *       tick, and counts them as the neighbour's in its model; a message taken from another drone waits until
 *       the model was confirmed after it came ({@link Neighbour});</li>
 *   <li>a lost datagram shows as a hello whose digest the model did not predict: the vector is asked for again and
 *       what is still missing sent again.</li>
 * </ol>
 *
 * The paper lets the receiver request what it lacks; here the sender offers what the receiver lacks, which moves
 * the same messages in one step less, and lets spray and wait's sender decide its handovers. With immunity (an
 * option), an id a vector lists as delivered is dropped from the buffer and listed in this drone's vector in turn,
 * so the news spreads as the messages did (the "vaccine" of Zhang, Neglia, Kurose and Towsley, "Performance
 * modeling of epidemic routing", Computer Networks 51(10), 2007); without it only the destination lists it, which
 * keeps anyone from sending it there again.
 */
final class DtnNode {

    /** Where the node's datagrams go: the drone's radio. */
    interface Air {
        boolean broadcast(ByteBuffer payload);

        boolean sendTo(int droneId, ByteBuffer payload);
    }

    /** What a node counts; the drone's counters. */
    static final class Counts {
        long created;
        long delivered;
        long relayed;
        long duplicates;
        long droppedTtl;
        long droppedBuffer;
        long droppedImmunity;
        long messagesSent;
        long hellosSent;
        long summaryRequestsSent;
        long summaryPartsSent;
        long bytesSent;
        long malformed;
    }

    private final int self;
    private final DtnSettings settings;
    private final Router router;
    private final Air air;
    private final MessageStore store;
    private final Map<Integer, Neighbour> neighbours = new TreeMap<>();
    private final Counts counts = new Counts();
    private final List<Message> created = new ArrayList<>();
    private final List<Delivery> deliveries = new ArrayList<>();
    private int nextSeq = 1;
    private long startNanos = -1;

    DtnNode(int self, DtnSettings settings, Router router, Air air) {
        this.self = self;
        this.settings = settings;
        this.router = router;
        this.air = air;
        this.store = new MessageStore(settings.bufferMessages(), settings.dropPolicy());
    }

    /** The test started: the buffer's occupancy is counted from now. */
    void start(long nowNanos) {
        startNanos = nowNanos;
        store.observeFrom(nowNanos);
    }

    /** Makes a message for {@code destination} now, into this drone's own buffer. */
    Message create(long nowNanos, int destination) {
        expire(nowNanos);
        Message m = new Message(new MessageId(self, nextSeq++), destination, nowNanos, settings.ttlNanos(),
                settings.messageBytes(), 0);
        counts.created++;
        created.add(m);
        take(m, router.initialCopies(), nowNanos);
        return m;
    }

    /** The periodic hello: the digest and length of this drone's summary vector, to everyone in range. */
    void hello(long nowNanos) {
        expire(nowNanos);
        send(0, Wire.hello(store.digest(), store.summarySize()));
    }

    /** One look at the radio: what arrived, then what to ask and what to send. */
    void tick(long nowNanos, List<Datagram> inbox) {
        expire(nowNanos);
        Set<Integer> askedUs = new LinkedHashSet<>();
        for (Datagram d : inbox) {
            receive(d, nowNanos, askedUs);
        }
        if (!askedUs.isEmpty()) {
            long[] summary = store.summary();
            for (int id : askedUs) {
                for (ByteBuffer part : Wire.summary(store.digest(), summary)) {
                    if (send(id, part)) {
                        counts.summaryPartsSent++;
                    }
                }
            }
        }
        for (Neighbour n : neighbours.values()) {
            List<Long> news = n.deliveredNews();
            if (settings.immunity()) {
                immunise(news, nowNanos);
            }
        }
        int budget = settings.messagesPerTick();
        long present = nowNanos - settings.neighbourTimeoutNanos();
        for (Neighbour n : neighbours.values()) {
            if (store.isEmpty() || budget == 0) {
                break;
            }
            if (n.heardNanos < present) {
                continue;
            }
            if (!n.current()) {
                if (nowNanos - n.requestedNanos >= settings.helloPeriodNanos()) {
                    n.requestedNanos = nowNanos;
                    if (send(n.id, Wire.summaryRequest())) {
                        counts.summaryRequestsSent++;
                    }
                }
                continue;
            }
            budget = offer(n, nowNanos, budget);
        }
    }

    /** The test ended: the occupancy is counted to now. */
    void finish(long nowNanos) {
        store.observe(nowNanos);
    }

    private void receive(Datagram d, long nowNanos, Set<Integer> askedUs) {
        Wire.Frame f = Wire.read(d.payload());
        if (f == null || d.senderId() == self) {
            counts.malformed++;
            return;
        }
        Neighbour n = neighbours.computeIfAbsent(d.senderId(), Neighbour::new);
        n.heardNanos = Math.max(n.heardNanos, d.receivedNanos());
        if (f instanceof Wire.Hello h) {
            n.heardHello(d.receivedNanos(), h.digest());
        } else if (f instanceof Wire.SummaryRequest) {
            askedUs.add(n.id);
        } else if (f instanceof Wire.SummaryPart p) {
            long[] whole = n.part(p);
            if (whole != null) {
                n.modelIs(p.digest(), whole, nowNanos);
            }
        } else if (f instanceof Wire.Data data) {
            n.sentUs(data.message().id().key());
            arrived(data.message(), data.copies(), n.id, nowNanos);
        }
    }

    /** The ids a neighbour is known to list as delivered: dropped here, and listed as delivered here too. */
    private void immunise(List<Long> delivered, long nowNanos) {
        for (long key : delivered) {
            MessageStore.Copy c = store.copy(key);
            long expires = c != null ? c.message.expiresNanos() : nowNanos + settings.ttlNanos();
            if (store.markDelivered(key, expires) && c != null) {
                store.remove(key);
                counts.droppedImmunity++;
            }
        }
    }

    private void arrived(Message sent, int copies, int fromId, long nowNanos) {
        if (sent.expired(nowNanos)) {
            counts.droppedTtl++;
            return;
        }
        Message m = sent.hopped();
        long key = m.id().key();
        if (m.destination() == self) {
            if (!store.markDelivered(key, m.expiresNanos())) {
                counts.duplicates++;
                return;
            }
            counts.delivered++;
            counts.relayed++;
            deliveries.add(new Delivery(m.id(), self, m.createdNanos(), nowNanos, m.hops(), m.bodyBytes(), fromId));
            return;
        }
        MessageStore.Copy held = store.copy(key);
        if (held != null) {
            held.copies += copies; // two handovers of spray and wait crossed: no copy is lost
            counts.duplicates++;
            return;
        }
        if (store.knowsDelivered(key) || m.id().source() == self) {
            counts.duplicates++;
            return;
        }
        if (take(m, copies, nowNanos)) {
            counts.relayed++;
        }
    }

    /** Into the buffer; false when the buffer refused it. */
    private boolean take(Message m, int copies, long nowNanos) {
        MessageStore.Added a = store.add(m, copies, nowNanos);
        if (!a.stored() || a.dropped() != null) {
            counts.droppedBuffer++;
        }
        return a.stored();
    }

    /** Sends {@code n} what it lacks, as the router says, within the budget; the budget left. */
    private int offer(Neighbour n, long nowNanos, int budget) {
        List<MessageStore.Copy> order = new ArrayList<>(store.size());
        for (MessageStore.Copy c : store.copies()) { // its own first: a delivery
            if (c.message.destination() == n.id) {
                order.add(c);
            }
        }
        for (MessageStore.Copy c : store.copies()) {
            if (c.message.destination() != n.id) {
                order.add(c);
            }
        }
        for (MessageStore.Copy c : order) {
            if (budget == 0) {
                break;
            }
            if (n.has(c.key()) || c.message.id().source() != self && n.confirmedNanos <= c.storedNanos) {
                continue; // it has it, or may have been sent it by another since it was taken here
            }
            Router.Handover h = router.plan(c, n.id);
            if (h == null) {
                continue;
            }
            if (send(n.id, Wire.data(c.message, h.give()))) {
                c.copies = h.keep();
                counts.messagesSent++;
                n.assume(c.key(), c.message.destination() == n.id, nowNanos);
                budget--;
            }
        }
        return budget;
    }

    private void expire(long nowNanos) {
        counts.droppedTtl += store.expire(nowNanos).size();
    }

    /** To everyone (0) or one drone; counted in bytes and hellos when it went on the air. */
    private boolean send(int to, ByteBuffer payload) {
        int bytes = payload.remaining();
        boolean sent = to == 0 ? air.broadcast(payload) : air.sendTo(to, payload);
        if (sent) {
            counts.bytesSent += bytes;
            if (to == 0) {
                counts.hellosSent++;
            }
        }
        return sent;
    }

    Counts counts() {
        return counts;
    }

    MessageStore store() {
        return store;
    }

    /** The messages it made, oldest first. */
    List<Message> created() {
        return List.copyOf(created);
    }

    /** The messages delivered to it, in the order they arrived. */
    List<Delivery> deliveries() {
        return List.copyOf(deliveries);
    }

    long startNanos() {
        return startNanos;
    }

    int self() {
        return self;
    }
}
