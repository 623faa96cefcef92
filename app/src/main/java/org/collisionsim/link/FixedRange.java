package org.collisionsim.link;

import java.util.random.RandomGenerator;

/** A beacon arrives iff the drones are closer than {@code rangeM}. */
public record FixedRange(double rangeM) implements LinkModel {

    public FixedRange {
        if (!(rangeM > 0) || Double.isInfinite(rangeM)) {
            throw new IllegalArgumentException("range must be a positive number of metres, got " + rangeM);
        }
    }

    @Override
    public boolean delivered(double distanceM, RandomGenerator rng) {
        return distanceM < rangeM;
    }

    @Override
    public double maxRangeM() {
        return rangeM;
    }

    @Override
    public String spec() {
        return "fixed:" + (rangeM == Math.rint(rangeM) ? Long.toString((long) rangeM) : Double.toString(rangeM));
    }
}
