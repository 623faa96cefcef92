package org.collisionsim.link;

import java.util.random.RandomGenerator;

/**
 * The thesis' field-measured 802.11a loss curve (SPEC §7) as the decoding draw, and its total-loss distance
 * (about 1 338 m) as the sensing range: what a receiver no longer hears at all it does not sense either.
 */
public record ThesisLoss() implements Propagation {

    @Override
    public double senseRangeM() {
        return new Wifi80211a().maxRangeM();
    }

    @Override
    public boolean decoded(double distanceM, RandomGenerator rng) {
        return rng.nextDouble() >= Wifi80211a.lossProbability(distanceM);
    }

    @Override
    public double powerDbm(double distanceM) {
        return Double.NaN;
    }

    @Override
    public double snrDb(double distanceM) {
        return Double.NaN;
    }

    @Override
    public String name() {
        return "";
    }
}
