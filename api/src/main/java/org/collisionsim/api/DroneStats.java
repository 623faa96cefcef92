package org.collisionsim.api;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * What a protocol reports of one drone at the end of a run; summary.txt, summary.json and the battery tables show
 * it.
 *
 * @param stateTimesS seconds in each of its states by name, in the order to show them; a state named
 *                    {@value #NORMAL} is the time it left the mission alone (the battery's "normal" column)
 * @param counters    whatever it counts, by name, in the order to show them; {@value #RISKS_SOLVED} also fills
 *                    the results' {@code risksSolved} field
 * @param measures    what it measures that is no count (a mean delay, a ratio), by name, in the order to show
 *                    them @since 1.1.0
 */
public record DroneStats(Map<String, Double> stateTimesS, Map<String, Long> counters, Map<String, Double> measures) {

    public static final String NORMAL = "NORMAL";
    public static final String RISKS_SOLVED = "risksSolved";
    /** A drone the protocol never ran on, or failed on. */
    public static final DroneStats NONE = new DroneStats(Map.of(), Map.of());

    public DroneStats {
        stateTimesS = Collections.unmodifiableMap(new LinkedHashMap<>(stateTimesS));
        counters = Collections.unmodifiableMap(new LinkedHashMap<>(counters));
        measures = Collections.unmodifiableMap(new LinkedHashMap<>(measures));
    }

    /** State times and counters, no measures (the API's first form). */
    public DroneStats(Map<String, Double> stateTimesS, Map<String, Long> counters) {
        this(stateTimesS, counters, Map.of());
    }
}
