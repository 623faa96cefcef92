package org.collisionsim.experiment;

import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.Map;
import org.collisionsim.clock.ClockMode;
import org.collisionsim.vehicle.LinkFaults;
import org.collisionsim.vehicle.Wind;

/**
 * How a run is carried out, beside its scenario. Durations are simulated time.
 *
 * @param drones            how many drones of the scenario fly (ids 1..drones)
 * @param speedup           simulated seconds per wall second
 * @param minAltitudeM      minimum flight altitude the missions were read with
 * @param seed              seed of every random choice in the run
 * @param bootTimeout       from start to every drone online with a usable GPS fix
 * @param takeOffTimeout    from take-off to every drone at 95 % of its altitude
 * @param stallTimeout      a drone in the test that neither moves 1 m nor reaches a waypoint for this long aborts
 * @param testTimeout       the whole test at most
 * @param recordTracks      keep every position report for drone-&lt;id&gt;.csv (the benchmark turns it off)
 * @param startJitter       each drone starts its mission after a random delay of up to this (seeded), as the
 *                          thesis' drones started one after another from the GUI; zero: all at once
 * @param wind              the wind the vehicles fly in
 * @param clock             virtual time, or wall time scaled by {@code speedup} (which virtual time ignores)
 * @param mavlinkFaults     faults injected on every drone's MAVLink link (virtual time only)
 * @param gpsNoiseM         standard deviation of the emulator's reported positions on each horizontal axis, metres
 */
public record ExperimentConfig(int drones, double speedup, double minAltitudeM, long seed, Duration bootTimeout,
                               Duration takeOffTimeout, Duration stallTimeout, Duration testTimeout,
                               boolean recordTracks, Duration startJitter, Wind wind, ClockMode clock,
                               LinkFaults mavlinkFaults, double gpsNoiseM) {

    /** Battery capacity set at setup so that autonomy never matters (SPEC §3). */
    public static final float HUGE_BATTERY_MAH = 500_000_000f;

    public static ExperimentConfig defaults(int drones, double speedup, double minAltitudeM, long seed) {
        return new ExperimentConfig(drones, speedup, minAltitudeM, seed, Duration.ofSeconds(180),
                Duration.ofSeconds(90), Duration.ofSeconds(60), Duration.ofHours(3), true, Duration.ZERO, Wind.CALM, ClockMode.SCALED,
                LinkFaults.NONE, 0);
    }

    public ExperimentConfig withRecordTracks(boolean record) {
        return new ExperimentConfig(drones, speedup, minAltitudeM, seed, bootTimeout, takeOffTimeout, stallTimeout,
                testTimeout, record, startJitter, wind, clock, mavlinkFaults, gpsNoiseM);
    }

    /** The same with start-time jitter and wind (the Monte-Carlo battery's sources of randomness). */
    public ExperimentConfig withDisturbances(Duration jitter, Wind newWind) {
        return new ExperimentConfig(drones, speedup, minAltitudeM, seed, bootTimeout, takeOffTimeout, stallTimeout,
                testTimeout, recordTracks, jitter, newWind, clock, mavlinkFaults, gpsNoiseM);
    }

    public ExperimentConfig withClock(ClockMode mode) {
        return new ExperimentConfig(drones, speedup, minAltitudeM, seed, bootTimeout, takeOffTimeout, stallTimeout,
                testTimeout, recordTracks, startJitter, wind, mode, mavlinkFaults, gpsNoiseM);
    }

    public ExperimentConfig withMavlinkFaults(LinkFaults faults) {
        return new ExperimentConfig(drones, speedup, minAltitudeM, seed, bootTimeout, takeOffTimeout, stallTimeout,
                testTimeout, recordTracks, startJitter, wind, clock, faults, gpsNoiseM);
    }

    public ExperimentConfig withGpsNoise(double sigmaM) {
        return new ExperimentConfig(drones, speedup, minAltitudeM, seed, bootTimeout, takeOffTimeout, stallTimeout,
                testTimeout, recordTracks, startJitter, wind, clock, mavlinkFaults, sigmaM);
    }

    public boolean virtual() {
        return clock == ClockMode.VIRTUAL;
    }

    /** Every value, for the results, so that a run can be repeated. */
    public Map<String, String> describe() {
        Map<String, String> m = new LinkedHashMap<>();
        m.put("drones", Integer.toString(drones));
        m.put("clock", clock.label());
        if (!virtual()) {
            m.put("speedup", Double.toString(speedup));
        }
        m.put("minAltitudeM", Double.toString(minAltitudeM));
        m.put("seed", Long.toString(seed));
        m.put("bootTimeoutS", Long.toString(bootTimeout.toSeconds()));
        m.put("takeOffTimeoutS", Long.toString(takeOffTimeout.toSeconds()));
        m.put("stallTimeoutS", Long.toString(stallTimeout.toSeconds()));
        m.put("testTimeoutS", Long.toString(testTimeout.toSeconds()));
        m.put("startJitterS", Double.toString(startJitter.toMillis() / 1000.0));
        m.put("wind", wind.spec());
        if (gpsNoiseM > 0) {
            m.put("gpsNoiseM", Double.toString(gpsNoiseM));
        }
        if (!mavlinkFaults.none()) {
            m.put("mavlinkFaults", mavlinkFaults.spec());
        }
        return m;
    }
}
