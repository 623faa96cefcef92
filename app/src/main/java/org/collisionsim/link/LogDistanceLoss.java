package org.collisionsim.link;

import java.util.random.RandomGenerator;

/**
 * Log-distance path loss with a receive threshold, as ns-3's defaults (LogDistancePropagationLossModel, exponent 3,
 * 46.6777 dB at 1 m for 5.15 GHz; 16.0206 dBm transmit power; a frame is detected from −82 dBm, the 802.11a
 * sensitivity at 6 Mbit/s) with the thesis' 5 dBi antennas at both ends: deterministic, no fading.
 */
public record LogDistanceLoss(double txPowerDbm, double antennaGainsDbi, double exponent, double referenceLossDb,
                              double thresholdDbm, double noiseDbm) implements Propagation {

    /** Thermal noise over 20 MHz (−101 dBm) plus ns-3's default 7 dB noise figure. */
    private static final double NOISE_DBM = -174 + 10 * Math.log10(20e6) + 7;

    public static LogDistanceLoss defaults() {
        return new LogDistanceLoss(16.0206, 5 + 5, 3, 46.6777, -82, NOISE_DBM);
    }

    @Override
    public double senseRangeM() {
        return Math.pow(10, (txPowerDbm + antennaGainsDbi - referenceLossDb - thresholdDbm) / (10 * exponent));
    }

    @Override
    public boolean decoded(double distanceM, RandomGenerator rng) {
        return powerDbm(distanceM) >= thresholdDbm;
    }

    @Override
    public double powerDbm(double distanceM) {
        // the model holds from its 1 m reference on
        return txPowerDbm + antennaGainsDbi - referenceLossDb - 10 * exponent * Math.log10(Math.max(1, distanceM));
    }

    @Override
    public double snrDb(double distanceM) {
        return powerDbm(distanceM) - noiseDbm;
    }

    @Override
    public String name() {
        return "logdistance";
    }
}
