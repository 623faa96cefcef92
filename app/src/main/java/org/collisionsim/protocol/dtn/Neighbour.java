package org.collisionsim.protocol.dtn;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/**
 * What a drone knows of another: when it last heard it, the digest its last hello announced, and a model of its
 * summary vector (the ids it has, held or delivered) made of the last vector it sent and of what was sent to it
 * since. The model is trusted while the other's hellos announce the digest the model predicts; a hello heard after
 * the last change the model assumed that announces another digest makes it stale, and the vector is asked for again.
 * A message this drone took from another is offered to it only once the model was confirmed after the message
 * came (a vector, or a hello with the predicted digest): another drone in range may have sent it the same message
 * meanwhile, and a hello that no longer matches shows it, so that dense swarms are spared the duplicates of a
 * broadcast storm, for at most a hello period more per hop. The model is kept when the drone goes out of range: met again with an unchanged digest, nothing is asked (the
 * paper's cache of recent encounters, by content rather than by time).
 */
final class Neighbour {

    /** Far enough in the past that no difference with it overflows. */
    static final long NEVER = Long.MIN_VALUE / 4;

    final int id;
    long heardNanos = NEVER;
    long helloNanos = NEVER;
    long helloDigest;
    private final Set<Long> has = new HashSet<>();
    /** Ids it was sent as their destination, not yet confirmed by a hello. */
    private final Set<Long> deliveredAssumed = new HashSet<>();
    /** Ids it is known to list as delivered, not yet taken by {@link #deliveredNews()}. */
    private final List<Long> deliveredNews = new ArrayList<>();
    private boolean modelled;
    private long expectedDigest;
    /** When the model last changed: a vector arrived, or something was sent to it. */
    private long modelNanos = NEVER;
    long requestedNanos = NEVER;
    /** When the model was last confirmed: its vector arrived, or a hello announced the digest it predicts. */
    long confirmedNanos = NEVER;
    // the vector being received, part by part
    private long partsDigest;
    private long[][] parts;
    private int partsMissing;

    Neighbour(int id) {
        this.id = id;
    }

    void heardHello(long atNanos, long digest) {
        heardNanos = Math.max(heardNanos, atNanos);
        helloNanos = atNanos;
        helloDigest = digest;
        if (modelled && digest == expectedDigest) {
            confirmedNanos = Math.max(confirmedNanos, atNanos);
            if (atNanos > modelNanos) { // what was sent to it arrived
                deliveredNews.addAll(deliveredAssumed);
                deliveredAssumed.clear();
            }
        }
    }

    /** The ids learnt to be delivered since the last call: listed so in its vector, or sent to it and confirmed. */
    List<Long> deliveredNews() {
        List<Long> news = List.copyOf(deliveredNews);
        deliveredNews.clear();
        return news;
    }

    /** Whether the model can be trusted: there is one, and no later hello contradicts it. */
    boolean current() {
        return modelled && (helloNanos <= modelNanos || helloDigest == expectedDigest);
    }

    boolean has(long key) {
        return has.contains(key);
    }

    /**
     * One part of its vector; the whole vector once the last part of one digest is in (the entries, in order), or
     * null. Parts of another digest start the vector anew.
     */
    long[] part(Wire.SummaryPart p) {
        if (parts == null || partsDigest != p.digest() || parts.length != p.parts()) {
            partsDigest = p.digest();
            parts = new long[p.parts()][];
            partsMissing = p.parts();
        }
        if (parts[p.part()] == null) {
            parts[p.part()] = p.entries();
            partsMissing--;
        }
        if (partsMissing > 0) {
            return null;
        }
        int n = 0;
        for (long[] part : parts) {
            n += part.length;
        }
        long[] all = new long[n];
        int i = 0;
        for (long[] part : parts) {
            System.arraycopy(part, 0, all, i, part.length);
            i += part.length;
        }
        parts = null;
        return all;
    }

    /** Its vector arrived whole at {@code nowNanos}: the model is that vector. */
    void modelIs(long digest, long[] entries, long nowNanos) {
        has.clear();
        deliveredAssumed.clear();
        for (long e : entries) {
            has.add(e >>> 1);
            if ((e & 1) != 0) {
                deliveredNews.add(e >>> 1);
            }
        }
        modelled = true;
        expectedDigest = digest;
        modelNanos = nowNanos;
        confirmedNanos = nowNanos;
    }

    /** A message was sent to it at {@code nowNanos}: it will hold it (or, its destination, list it delivered). */
    void assume(long key, boolean delivered, long nowNanos) {
        if (has.add(key)) {
            expectedDigest ^= MessageStore.mix(MessageStore.entry(key, delivered));
            if (delivered) {
                deliveredAssumed.add(key);
            }
        }
        modelNanos = nowNanos;
    }

    /** It sent this drone a message: it has it, whatever the model said (the digest is left to its hellos). */
    void sentUs(long key) {
        has.add(key);
    }
}
