package org.collisionsim.link;

import java.util.random.RandomGenerator;

/**
 * 802.11a, 5 GHz channel 36, 5 dBi antennas, measured in the field with 1500-byte packets at 50 packets/s:
 * loss probability {@code p(d) = 5.335e-7·d² + 3.395e-5·d}, clamped to [0, 1].
 */
public record Wifi80211a() implements LinkModel {

    private static final double A = 5.335e-7;
    private static final double B = 3.395e-5;
    /** Where p(d) reaches 1 (about 1337.6 m): the positive root of A·d² + B·d − 1. */
    private static final double TOTAL_LOSS_M = (-B + Math.sqrt(B * B + 4 * A)) / (2 * A);

    public static double lossProbability(double distanceM) {
        double d = Math.max(0, distanceM);
        return Math.min(1.0, A * d * d + B * d);
    }

    @Override
    public boolean delivered(double distanceM, RandomGenerator rng) {
        return distanceM < TOTAL_LOSS_M && rng.nextDouble() >= lossProbability(distanceM);
    }

    @Override
    public double maxRangeM() {
        return TOTAL_LOSS_M;
    }

    @Override
    public String spec() {
        return "80211a";
    }
}
