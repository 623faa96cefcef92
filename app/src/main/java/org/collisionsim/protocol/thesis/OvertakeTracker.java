package org.collisionsim.protocol.thesis;

import org.collisionsim.api.UtmPoint;

/**
 * Tells when the passing (higher-priority) drone has gone by the stopped one (thesis §8.5.3): while it
 * approaches, its distance to the stopped drone shrinks; once that distance has grown over the given number of
 * consecutive samples, it has passed.
 */
public final class OvertakeTracker {

    private final int growingSamples;
    private double lastDistanceM = Double.NaN;
    private int growing;

    public OvertakeTracker(int growingSamples) {
        if (growingSamples < 1) {
            throw new IllegalArgumentException("need at least one growing sample, got " + growingSamples);
        }
        this.growingSamples = growingSamples;
    }

    /** Forget earlier samples (a new overtaking begins). */
    public void reset() {
        lastDistanceM = Double.NaN;
        growing = 0;
    }

    /** One sample: where the passing drone is and where the stopped one is (horizontal distance). */
    public void observe(UtmPoint passing, UtmPoint stopped) {
        double d = passing.horizontalDistanceM(stopped);
        if (!Double.isNaN(lastDistanceM)) {
            growing = d > lastDistanceM ? growing + 1 : 0;
        }
        lastDistanceM = d;
    }

    public boolean hasPassed() {
        return growing >= growingSamples;
    }
}
