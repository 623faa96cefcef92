package org.collisionsim.experiment;

import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.Map;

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
 */
public record ExperimentConfig(int drones, double speedup, double minAltitudeM, long seed, Duration bootTimeout,
                               Duration takeOffTimeout, Duration stallTimeout, Duration testTimeout,
                               boolean recordTracks) {

    /** Battery capacity set at setup so that autonomy never matters (SPEC §3). */
    public static final float HUGE_BATTERY_MAH = 500_000_000f;

    public static ExperimentConfig defaults(int drones, double speedup, double minAltitudeM, long seed) {
        return new ExperimentConfig(drones, speedup, minAltitudeM, seed, Duration.ofSeconds(180),
                Duration.ofSeconds(90), Duration.ofSeconds(60), Duration.ofHours(3), true);
    }

    public ExperimentConfig withRecordTracks(boolean record) {
        return new ExperimentConfig(drones, speedup, minAltitudeM, seed, bootTimeout, takeOffTimeout, stallTimeout,
                testTimeout, record);
    }

    /** Every value, for the results, so that a run can be repeated. */
    public Map<String, String> describe() {
        Map<String, String> m = new LinkedHashMap<>();
        m.put("drones", Integer.toString(drones));
        m.put("speedup", Double.toString(speedup));
        m.put("minAltitudeM", Double.toString(minAltitudeM));
        m.put("seed", Long.toString(seed));
        m.put("bootTimeoutS", Long.toString(bootTimeout.toSeconds()));
        m.put("takeOffTimeoutS", Long.toString(takeOffTimeout.toSeconds()));
        m.put("stallTimeoutS", Long.toString(stallTimeout.toSeconds()));
        m.put("testTimeoutS", Long.toString(testTimeout.toSeconds()));
        return m;
    }
}
