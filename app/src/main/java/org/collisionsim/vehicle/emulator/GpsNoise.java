package org.collisionsim.vehicle.emulator;

import java.util.SplittableRandom;

/**
 * The error of a GPS fix: on each horizontal axis a first-order Gauss–Markov process of standard deviation
 * {@code sigmaM} and correlation time {@value #CORRELATION_S} s (a receiver's position wanders slowly; it does not
 * jump from one report to the next). Only the reported position carries it; the copter flies its true one, as a
 * real copter flies where it is while its EKF believes its GPS.
 */
final class GpsNoise {

    static final double CORRELATION_S = 30;

    private final double sigmaM;
    private final SplittableRandom random;
    private double eastM;
    private double northM;
    private long lastNanos = Long.MIN_VALUE;

    GpsNoise(double sigmaM, SplittableRandom random) {
        if (!(sigmaM >= 0)) {
            throw new IllegalArgumentException("GPS noise must be at least 0 m, got " + sigmaM);
        }
        this.sigmaM = sigmaM;
        this.random = random;
    }

    static GpsNoise none() {
        return new GpsNoise(0, new SplittableRandom(0));
    }

    /** The error at {@code nowNanos}, east and north in metres; {0, 0} without noise (no draw is made). */
    double[] at(long nowNanos) {
        if (sigmaM == 0) {
            return new double[] {0, 0};
        }
        if (lastNanos == Long.MIN_VALUE) {
            eastM = sigmaM * random.nextGaussian();
            northM = sigmaM * random.nextGaussian();
        } else if (nowNanos > lastNanos) {
            double keep = Math.exp(-(nowNanos - lastNanos) / 1e9 / CORRELATION_S);
            double fresh = sigmaM * Math.sqrt(1 - keep * keep);
            eastM = keep * eastM + fresh * random.nextGaussian();
            northM = keep * northM + fresh * random.nextGaussian();
        }
        lastNanos = Math.max(lastNanos, nowNanos);
        return new double[] {eastM, northM};
    }
}
