package org.collisionsim.protocol.dtn;

import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
import java.util.HashMap;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * One drone's messages: the copies it carries for others (a buffer of at most {@code capacity} messages, the
 * overflow settled by a {@link DropPolicy}), and the ids it knows to be delivered: those delivered to it, and, with
 * immunity, those it heard were delivered elsewhere. Both kinds are kept until the message expires.
 *
 * <p>Its summary vector (Vahdat and Becker, "Epidemic Routing for Partially-Connected Ad Hoc Networks", Duke
 * CS-2000-06, §3) lists every id of both kinds, each as an <em>entry</em> {@code key << 1 | delivered}; its digest is
 * the XOR of a 64-bit mix of the entries, kept as entries come and go, so that a hello can say in 8 bytes whether
 * the vector changed. Pure: times are the caller's.
 */
final class MessageStore {

    /** A copy held: the message, the copies it stands for (spray and wait; 0 under epidemic), when it was taken. */
    static final class Copy {
        final Message message;
        int copies;
        final long storedNanos;

        Copy(Message message, int copies, long storedNanos) {
            this.message = message;
            this.copies = copies;
            this.storedNanos = storedNanos;
        }

        long key() {
            return message.id().key();
        }
    }

    /** What became of a message offered to the buffer: taken or not, and the copy it pushed out, if any. */
    record Added(boolean stored, Copy dropped) {
    }

    private final int capacity;
    private final DropPolicy policy;
    /** The copies held, in the order they were taken. */
    private final LinkedHashMap<Long, Copy> held = new LinkedHashMap<>();
    /** Ids known to be delivered, with when they expire. */
    private final Map<Long, Long> delivered = new HashMap<>();
    private long digest;
    // the buffer's occupancy over time
    private long observedNanos = -1;
    private double messageNanos;
    private long carryingNanos;
    private int max;

    MessageStore(int capacity, DropPolicy policy) {
        if (capacity < 1) {
            throw new IllegalArgumentException("a buffer holds at least one message: " + capacity);
        }
        this.capacity = capacity;
        this.policy = policy;
    }

    /** A 64-bit mix of an entry (the finaliser of SplittableRandom's SplitMix64): a good digest under XOR. */
    static long mix(long entry) {
        long z = entry + 0x9e3779b97f4a7c15L;
        z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
        z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
        return z ^ (z >>> 31);
    }

    static long entry(long key, boolean delivered) {
        return key << 1 | (delivered ? 1 : 0);
    }

    /**
     * Offers a copy: taken when there is room; when the buffer is full, the policy's victim makes room (OLDEST,
     * FIFO) or the copy is refused (TAIL). The caller checks first that it holds no copy of it.
     */
    Added add(Message m, int copies, long nowNanos) {
        observe(nowNanos);
        Copy dropped = null;
        if (held.size() >= capacity) {
            if (policy == DropPolicy.TAIL) {
                return new Added(false, null);
            }
            dropped = victim();
            remove(dropped.key());
        }
        Copy c = new Copy(m, copies, nowNanos);
        held.put(c.key(), c);
        digest ^= mix(entry(c.key(), false));
        max = Math.max(max, held.size());
        return new Added(true, dropped);
    }

    private Copy victim() {
        Iterator<Copy> it = held.values().iterator();
        Copy v = it.next(); // FIFO: the first taken
        if (policy == DropPolicy.OLDEST) {
            while (it.hasNext()) {
                Copy c = it.next();
                if (c.message.createdNanos() < v.message.createdNanos()) {
                    v = c;
                }
            }
        }
        return v;
    }

    /** Gives up a copy (an immunity drop); the copy, or null when none was held. */
    Copy remove(long key) {
        Copy c = held.remove(key);
        if (c != null) {
            digest ^= mix(entry(key, false));
        }
        return c;
    }

    /** Files an id as delivered until {@code expiresNanos}; false when it already was. */
    boolean markDelivered(long key, long expiresNanos) {
        if (delivered.containsKey(key)) {
            return false;
        }
        delivered.put(key, expiresNanos);
        digest ^= mix(entry(key, true));
        return true;
    }

    /** Drops what expired by now, delivered ids included; the copies dropped, in the order they were taken. */
    List<Copy> expire(long nowNanos) {
        observe(nowNanos);
        List<Copy> gone = new ArrayList<>();
        for (Iterator<Copy> it = held.values().iterator(); it.hasNext(); ) {
            Copy c = it.next();
            if (c.message.expired(nowNanos)) {
                it.remove();
                digest ^= mix(entry(c.key(), false));
                gone.add(c);
            }
        }
        for (Iterator<Map.Entry<Long, Long>> it = delivered.entrySet().iterator(); it.hasNext(); ) {
            Map.Entry<Long, Long> e = it.next();
            if (nowNanos >= e.getValue()) {
                it.remove();
                digest ^= mix(entry(e.getKey(), true));
            }
        }
        return gone;
    }

    boolean holds(long key) {
        return held.containsKey(key);
    }

    boolean knowsDelivered(long key) {
        return delivered.containsKey(key);
    }

    Copy copy(long key) {
        return held.get(key);
    }

    /** The copies held, in the order they were taken. */
    Collection<Copy> copies() {
        return Collections.unmodifiableCollection(held.values());
    }

    int size() {
        return held.size();
    }

    boolean isEmpty() {
        return held.isEmpty();
    }

    long digest() {
        return digest;
    }

    /** How many entries its summary vector has. */
    int summarySize() {
        return held.size() + delivered.size();
    }

    /** Every entry of the summary vector: the copies held, in the order taken, then the delivered ids. */
    long[] summary() {
        long[] s = new long[held.size() + delivered.size()];
        int i = 0;
        for (long key : held.keySet()) {
            s[i++] = entry(key, false);
        }
        List<Long> done = new ArrayList<>(delivered.keySet());
        Collections.sort(done); // a hash map's order is no order: keep the bytes on the air repeatable
        for (long key : done) {
            s[i++] = entry(key, true);
        }
        return s;
    }

    /** Accounts the buffer's occupancy up to now (called before every change, and at the end). */
    void observe(long nowNanos) {
        if (observedNanos >= 0 && nowNanos > observedNanos) {
            messageNanos += (double) held.size() * (nowNanos - observedNanos);
            if (!held.isEmpty()) {
                carryingNanos += nowNanos - observedNanos;
            }
        }
        observedNanos = Math.max(observedNanos, nowNanos);
    }

    /** Starts the occupancy's account at {@code nowNanos} (the test's start). */
    void observeFrom(long nowNanos) {
        observedNanos = nowNanos;
    }

    /** The time-weighted mean number of messages held from {@code fromNanos} to the last observation. */
    double meanOccupancy(long fromNanos) {
        long span = observedNanos - fromNanos;
        return span > 0 ? messageNanos / span : held.size();
    }

    /** Nanoseconds the buffer held at least one message, to the last observation. */
    long carryingNanos() {
        return carryingNanos;
    }

    /** The most messages it held at once. */
    int maxOccupancy() {
        return max;
    }
}
