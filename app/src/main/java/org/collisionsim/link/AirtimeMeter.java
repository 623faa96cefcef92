package org.collisionsim.link;

import java.util.Arrays;

/**
 * The channel's load over a run: every frame put on the air adds its 802.11a airtime ({@link Airtime}) to the
 * second it was sent in, counted from the first frame. The load of a second is its airtime over that second: the
 * share of the channel the frames need (overlapping frames count twice, so over 1 means they cannot all fit).
 * Mean over the seconds from the first frame to the last, and the busiest second.
 */
public final class AirtimeMeter {

    private static final long SECOND_NANOS = 1_000_000_000L;

    private long firstNanos = Long.MIN_VALUE;
    private long[] airtimeNanos = new long[64];
    private int seconds;
    private long totalNanos;

    /** A frame of {@code payloadBytes} went on the air at {@code atNanos}, at {@code rateMbps}. */
    public void frame(long atNanos, int payloadBytes, int rateMbps) {
        if (firstNanos == Long.MIN_VALUE) {
            firstNanos = atNanos;
        }
        int second = (int) Math.max(0, (atNanos - firstNanos) / SECOND_NANOS);
        if (second >= airtimeNanos.length) {
            airtimeNanos = Arrays.copyOf(airtimeNanos, Math.max(second + 1, airtimeNanos.length * 2));
        }
        long ns = Airtime.frameNs(payloadBytes, rateMbps);
        airtimeNanos[second] += ns;
        totalNanos += ns;
        seconds = Math.max(seconds, second + 1);
    }

    /** Mean load per second from the first frame's second to the last's; NaN without frames. */
    public double meanLoad() {
        return seconds == 0 ? Double.NaN : totalNanos / (double) seconds / SECOND_NANOS;
    }

    /** The load of the busiest second; NaN without frames. */
    public double peakLoad() {
        long max = 0;
        for (int i = 0; i < seconds; i++) {
            max = Math.max(max, airtimeNanos[i]);
        }
        return seconds == 0 ? Double.NaN : max / (double) SECOND_NANOS;
    }
}
