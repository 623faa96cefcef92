package org.collisionsim.report;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * One drone's results.
 *
 * @param flightTimeS       from the start of the test to this drone's landing (disarmed); to the end of the run
 *                          when it did not land
 * @param stateTimesS       seconds spent in each protocol state, keyed by state name (NORMAL ... EMERGENCY_LAND)
 * @param risksSolved       avoidance events this drone took part in
 * @param track             its position reports (not serialised into summary.json)
 * @param counters          what the protocol counted on this drone, by name
 * @param protocolFailure   why the protocol stopped on this drone before the end (it threw or blocked), or ""
 * @param mavlinkResends    orders (and steps of one) the controller sent again for want of an answer
 * @param measures          what the protocol measured on this drone that is no count, by name
 */
public record DroneResult(int id, double speedMps, double flightTimeS, boolean landed, int waypointsReached,
                          Map<String, Double> stateTimesS, int risksSolved, boolean emergencyLanded,
                          List<TrackSample> track, Map<String, Long> counters, String protocolFailure,
                          long mavlinkResends, Map<String, Double> measures) {

    public DroneResult {
        measures = Collections.unmodifiableMap(new LinkedHashMap<>(measures));
        stateTimesS = Collections.unmodifiableMap(new LinkedHashMap<>(stateTimesS));
        track = List.copyOf(track);
        counters = Collections.unmodifiableMap(new LinkedHashMap<>(counters));
    }

    /** A drone whose protocol measured nothing but counts. */
    public DroneResult(int id, double speedMps, double flightTimeS, boolean landed, int waypointsReached,
                       Map<String, Double> stateTimesS, int risksSolved, boolean emergencyLanded,
                       List<TrackSample> track, Map<String, Long> counters, String protocolFailure,
                       long mavlinkResends) {
        this(id, speedMps, flightTimeS, landed, waypointsReached, stateTimesS, risksSolved, emergencyLanded, track,
                counters, protocolFailure, mavlinkResends, Map.of());
    }

    /** A drone of a protocol that counts nothing and never failed. */
    public DroneResult(int id, double speedMps, double flightTimeS, boolean landed, int waypointsReached,
                       Map<String, Double> stateTimesS, int risksSolved, boolean emergencyLanded,
                       List<TrackSample> track) {
        this(id, speedMps, flightTimeS, landed, waypointsReached, stateTimesS, risksSolved, emergencyLanded, track,
                Map.of(), "", 0);
    }
}
