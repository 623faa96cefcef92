package org.collisionsim.link;

import java.io.IOException;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;

/**
 * The figures of docs/link.md, the same way for every link model: delivery against distance for two drones, and
 * contention among hovering drones beaconing at 5 Hz. A per-beacon model is judged frame by frame
 * ({@link PerBeaconChannel}); a shared channel runs as the in-memory medium runs it.
 */
public final class LinkBench {

    /** Where the drones are: any UTM point far from the origin, as in a run. */
    private static final double EAST_M = 700_000;
    private static final double NORTH_M = 4_400_000;
    private static final double ALT_M = 10;
    private static final long BEACON_PERIOD_NANOS = 200_000_000;
    /** The thesis' beacon with its default 50 points: 28-byte header + 50 × 12 bytes. */
    public static final int BEACON_BYTES = 28 + 50 * 12;

    /** One distance: {@code delivered} of {@code sent} frames arrived. */
    public record DistancePoint(double distanceM, long sent, long delivered) {
        public double ratio() {
            return delivered / (double) sent;
        }
    }

    /**
     * {@code drones} hovering for {@code seconds}: frames sent, receptions possible (sent × (drones − 1)) and
     * delivered, losses by collision, frames deferred, the airtime the frames need per second of channel (sum over
     * senders, so overlaps count twice) and the mean send-to-reception latency.
     */
    public record ContentionPoint(int drones, long sent, long possible, long delivered, long lostByCollision,
                                  long deferred, double airtimeLoad, double meanLatencyMs) {
        public double ratio() {
            return delivered / (double) possible;
        }
    }

    private LinkBench() {
    }

    /** Node 0 sends {@code frames} frames of {@code sizeBytes} at 50 per second (the thesis' test) to node 1. */
    public static List<DistancePoint> distance(LinkModel link, double[] distancesM, int frames, int sizeBytes,
                                               long seed) throws IOException {
        List<DistancePoint> out = new ArrayList<>();
        for (double d : distancesM) {
            try (Channel ch = open(link, 2, seed)) {
                ch.place(0, EAST_M, NORTH_M, ALT_M);
                ch.place(1, EAST_M + d, NORTH_M, ALT_M);
                long delivered = 0;
                for (int i = 0; i < frames; i++) {
                    delivered += ch.advance(i * 20_000_000L).size();
                    ch.transmit(0, i, sizeBytes);
                }
                delivered += ch.advance(frames * 20_000_000L + BEACON_PERIOD_NANOS).size();
                out.add(new DistancePoint(d, frames, delivered));
            }
        }
        return out;
    }

    /**
     * {@code drones} at random within a disc of {@code diameterM}, beaconing {@link #BEACON_BYTES} every 200 ms,
     * each from a random phase, for {@code seconds}.
     */
    public static ContentionPoint contention(LinkModel link, int drones, double diameterM, double seconds, long seed)
            throws IOException {
        SplittableRandom rng = new SplittableRandom(seed);
        long endNanos = (long) (seconds * 1e9);
        try (Channel ch = open(link, drones, rng.nextLong())) {
            long[] phase = new long[drones];
            for (int i = 0; i < drones; i++) {
                double r = diameterM / 2 * Math.sqrt(rng.nextDouble());
                double a = 2 * Math.PI * rng.nextDouble();
                ch.place(i, EAST_M + r * Math.cos(a), NORTH_M + r * Math.sin(a), ALT_M);
                phase[i] = rng.nextLong(BEACON_PERIOD_NANOS);
            }
            // every send in time order: drone i sends at phase[i] + k · period
            List<long[]> sends = new ArrayList<>();
            for (int i = 0; i < drones; i++) {
                for (long t = phase[i]; t < endNanos; t += BEACON_PERIOD_NANOS) {
                    sends.add(new long[] {t, i});
                }
            }
            sends.sort((x, y) -> x[0] != y[0] ? Long.compare(x[0], y[0]) : Long.compare(x[1], y[1]));
            Map<Long, Long> sentAt = new HashMap<>();
            long delivered = 0;
            double latencyNanos = 0;
            long id = 0;
            List<Reception> got = new ArrayList<>();
            for (long[] s : sends) {
                got.addAll(ch.advance(s[0]));
                sentAt.put(id, s[0]);
                ch.transmit((int) s[1], id++, BEACON_BYTES);
            }
            got.addAll(ch.advance(endNanos + BEACON_PERIOD_NANOS));
            for (Reception r : got) {
                delivered++;
                latencyNanos += r.atNanos() - sentAt.get(r.frameId());
            }
            long collided = 0;
            long deferred = 0;
            for (ChannelCounters c : ch.counters()) {
                collided += c.lostByCollision();
                deferred += c.deferred();
            }
            long sent = sends.size();
            double load = sent * Airtime.frameNs(BEACON_BYTES, link.rateMbps()) / (seconds * 1e9);
            return new ContentionPoint(drones, sent, sent * (drones - 1), delivered, collided, deferred, load,
                    delivered == 0 ? Double.NaN : latencyNanos / delivered / 1e6);
        }
    }

    private static Channel open(LinkModel link, int nodes, long seed) throws IOException {
        return link instanceof SharedChannel shared ? shared.open(nodes, seed) : new PerBeaconChannel(link, nodes, seed);
    }
}
