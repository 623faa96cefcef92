package org.collisionsim.vehicle.emulator;

import java.util.SplittableRandom;
import org.collisionsim.api.GeoPoint;

/**
 * Makes a host's copters: each gets its gusts and its GPS errors from streams of their own of the wind seed, split
 * off in the order the copters are made, so a run's wind and GPS are the same on every host.
 */
final class CopterMaker {

    /** Mixed into the wind seed (a run's seed), so that the gusts are not the run's other random draws. */
    private static final long WIND_STREAM = 0x5eed_0f_a1_4_9057L;
    /** Likewise for the GPS errors. */
    private static final long GPS_STREAM = 0x5eed_0f_6b5_0e44L;

    private final SplittableRandom windStreams;
    private final SplittableRandom gpsStreams;

    CopterMaker(EmulatorOptions options) {
        this.windStreams = new SplittableRandom(options.windSeed() ^ WIND_STREAM);
        this.gpsStreams = new SplittableRandom(options.windSeed() ^ GPS_STREAM);
    }

    synchronized EmulatedCopter make(GeoPoint home, double headingDeg, EmulatorOptions options, long bootNanos) {
        return new EmulatedCopter(home, headingDeg, options, bootNanos,
                new WindGusts(options.wind(), windStreams.split()),
                new GpsNoise(options.gpsNoiseM(), gpsStreams.split()));
    }
}
