package org.collisionsim.fidelity;

import java.util.List;

/**
 * One drone's flight cut into phases, seconds of its own clock. From the start of the test to the disarm (the
 * run's flight time) the phases follow one
 * another without gap or overlap, so they add up to {@link #totalS()}: acceleration, then per leg a cruise and, at
 * each waypoint between legs, a turn, then deceleration, descent and touchdown to disarm. The take-off comes before
 * AUTO and is not part of the total (the test starts after it).
 *
 * @param takeOffS          lift-off to 95 % of the cruise altitude
 * @param accelerationS     the start of the test (speed, current waypoint, AUTO) to the first moment at 95 % of
 *                          the cruise speed
 * @param cruiseS           per leg, the time at 95 % of the cruise speed or more (outside turns); 0 for a short leg
 *                          that never gets back to it, whose slow stretch the turns at its two ends share
 * @param turns             per waypoint between legs, in order
 * @param decelerationS     the last moment at 95 % of the cruise speed to the first below {@link
 *                          PhaseSplitter#STOPPED_MPS}
 * @param descentS          that moment to touchdown
 * @param touchdownToDisarmS touchdown to the first report disarmed
 * @param totalS            the start of the test to the first report disarmed
 */
public record FlightPhases(double takeOffS, double accelerationS, List<Double> cruiseS, List<Turn> turns,
                           double decelerationS, double descentS, double touchdownToDisarmS, double totalS) {

    /**
     * A turn at a waypoint.
     *
     * @param durationS  around the waypoint, the time below 95 % of the cruise speed (0 if the copter kept it)
     * @param cornerCutM how far the track passes from the waypoint
     */
    public record Turn(double durationS, double cornerCutM) {
    }

    public FlightPhases {
        cruiseS = List.copyOf(cruiseS);
        turns = List.copyOf(turns);
    }
}
