package org.collisionsim.link;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

/**
 * A per-beacon {@link LinkModel} seen as a {@link Channel}, for side-by-side figures: every frame is judged alone
 * for every other node, at once, with no airtime, deferral or collision.
 */
final class PerBeaconChannel implements Channel {

    private final LinkModel link;
    private final SplittableRandom rng;
    private final double[][] positions;
    private final long[] sent;
    private final long[] received;
    private final List<Reception> pending = new ArrayList<>();
    private long nowNanos;

    PerBeaconChannel(LinkModel link, int nodes, long seed) {
        this.link = link;
        this.rng = new SplittableRandom(seed);
        this.positions = new double[nodes][];
        this.sent = new long[nodes];
        this.received = new long[nodes];
    }

    @Override
    public void place(int node, double xM, double yM, double zM) {
        positions[node] = new double[] {xM, yM, zM};
    }

    @Override
    public void transmit(int node, long frameId, int sizeBytes) {
        sent[node]++;
        double[] from = positions[node];
        for (int r = 0; r < positions.length; r++) {
            double[] to = positions[r];
            if (r == node || from == null || to == null) {
                continue;
            }
            double d = Math.sqrt(Math.pow(to[0] - from[0], 2) + Math.pow(to[1] - from[1], 2)
                    + Math.pow(to[2] - from[2], 2));
            if (link.delivered(d, rng)) {
                received[r]++;
                pending.add(new Reception(r, frameId, nowNanos, Double.NaN, Double.NaN));
            }
        }
    }

    @Override
    public List<Reception> advance(long nowNanos) {
        this.nowNanos = nowNanos;
        List<Reception> out = List.copyOf(pending);
        pending.clear();
        return out;
    }

    @Override
    public List<ChannelCounters> counters() {
        long all = 0;
        for (long s : sent) {
            all += s;
        }
        List<ChannelCounters> out = new ArrayList<>();
        for (int i = 0; i < sent.length; i++) {
            out.add(new ChannelCounters(i, sent[i], received[i], all - sent[i] - received[i], 0, 0));
        }
        return out;
    }

    @Override
    public void close() {
        pending.clear();
    }
}
