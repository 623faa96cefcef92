package org.collisionsim.link;

import java.util.random.RandomGenerator;

/** Every beacon arrives, at any distance. */
public record Unrestricted() implements LinkModel {

    @Override
    public boolean delivered(double distanceM, RandomGenerator rng) {
        return true;
    }

    @Override
    public double maxRangeM() {
        return Double.POSITIVE_INFINITY;
    }

    @Override
    public String spec() {
        return "unrestricted";
    }
}
