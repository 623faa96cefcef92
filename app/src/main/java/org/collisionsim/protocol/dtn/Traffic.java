package org.collisionsim.protocol.dtn;

import java.util.Locale;
import java.util.random.RandomGenerator;

/**
 * One drone's traffic generator: when it makes its next message and for whom, drawn from the drone's own random
 * numbers ({@code DroneContext.random()}, seeded from the run's seed and the drone), so a run repeats. Destinations
 * are uniform over the other drones; gaps are exponential (Poisson traffic, as in Vahdat and Becker's and most DTN
 * evaluations) or fixed, the first one after a uniform phase so that drones do not all make theirs at once.
 */
final class Traffic {

    enum Arrivals {
        EXPONENTIAL, FIXED;

        String key() {
            return name().toLowerCase(Locale.ROOT);
        }

        static Arrivals of(String key) {
            return valueOf(key.toUpperCase(Locale.ROOT));
        }
    }

    private final RandomGenerator random;
    private final Arrivals arrivals;
    private final double meanS;
    private final int self;
    private final int droneCount;

    Traffic(RandomGenerator random, Arrivals arrivals, double meanS, int self, int droneCount) {
        if (!(meanS > 0)) {
            throw new IllegalArgumentException("a mean gap must be positive: " + meanS);
        }
        this.random = random;
        this.arrivals = arrivals;
        this.meanS = meanS;
        this.self = self;
        this.droneCount = droneCount;
    }

    /** Whether there is anyone to write to. */
    boolean active() {
        return droneCount > 1;
    }

    /** The wait before the first message, from the test's start. */
    long firstGapNanos() {
        return arrivals == Arrivals.FIXED ? nanos(random.nextDouble() * meanS) : nextGapNanos();
    }

    /** The wait between two messages. */
    long nextGapNanos() {
        if (arrivals == Arrivals.FIXED) {
            return nanos(meanS);
        }
        return nanos(-meanS * Math.log(1 - random.nextDouble())); // 1 - U in (0, 1]: finite
    }

    /** A destination drawn uniformly among the other drones. */
    int destination() {
        int d = 1 + random.nextInt(droneCount - 1);
        return d >= self ? d + 1 : d;
    }

    private static long nanos(double s) {
        return Math.max(1, Math.round(s * 1e9));
    }
}
