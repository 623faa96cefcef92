package org.collisionsim.fidelity;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.function.IntPredicate;
import java.util.stream.IntStream;
import org.collisionsim.fidelity.FlightTrack.Point;

/**
 * Cuts a flown track into {@link FlightPhases}: pure, from the track and the mission alone, so that a SITL run and an
 * emulator run are cut by the same rules. The rules read speed and altitude only, as the researcher would from the
 * plots: "at cruise" is 95 % of the cruise speed or more, "stopped" under {@link #STOPPED_MPS}, "on the ground" at
 * most {@link #TOUCHDOWN_M}. The speed is the one flown between the reported positions ({@link #flownSpeeds}), not
 * the reported one: SITL's (its EKF velocity) is off the speed it flies by a slowly varying −1.5 … +1 % while its
 * positions agree with it, which is enough to move a 95 % crossing by seconds (docs/emulator-fidelity.md, "Turns").
 */
public final class PhaseSplitter {

    /** At cruise from this fraction of the cruise speed: SITL wanders ±1 % about it, and nears it slowly. */
    static final double AT_CRUISE = 0.95;
    /** Stopped under this: SITL drifts back at up to 1.6 m/s after a hard stop, so the first dip counts. */
    static final double STOPPED_MPS = 0.5;
    /** On the ground at or below this relative altitude (SITL reads −0.01 m there). */
    static final double TOUCHDOWN_M = 0.1;
    /** Lifted off above this. */
    static final double LIFT_OFF_M = 0.2;
    /** A waypoint has been passed once the track is this much farther from it than at its closest. */
    static final double PASSED_M = 30;
    /**
     * Half-width of the window the speed flown is read over, seconds of the vehicle's clock. Over one 0.1 s report
     * the positions' 1e-7° (about 1 cm) and time_boot_ms's 1 ms make the speed jitter by 1–2 %, enough to flicker
     * across 95 %; over 1 s the emulator's exact flight reads within 0.15 % of its cruise, while a turn's dip of
     * some seconds loses only centimetres per second of its depth and a steady change of speed is not shifted.
     */
    static final double SPEED_WINDOW_S = 0.5;

    private PhaseSplitter() {
    }

    /**
     * @param waypoints the mission's positions in the track's frame, {east, north}: the start, then every waypoint
     *                  in order (the legs run between them)
     * @param cruiseMps the speed the mission asks for
     * @param flightS   the run's flight time of this drone (summary.json: from the start of the test to the disarm,
     *                  on its own clock): where the test started, which 1 Hz HEARTBEATs cannot say to better than a
     *                  second; NaN to start at the first report in AUTO
     * @throws IllegalArgumentException when the track lacks a phase (never in AUTO, never at cruise, never
     *                                  disarmed): the message says which
     */
    public static FlightPhases split(FlightTrack track, List<double[]> waypoints, double cruiseMps, double flightS) {
        List<Point> p = track.points();
        double[] v = flownSpeeds(p);
        double atCruise = AT_CRUISE * cruiseMps;
        int auto = first(p, 0, i -> "AUTO".equals(p.get(i).mode()), "never in AUTO");
        int disarm = first(p, auto, i -> !p.get(i).armed(), "never disarmed after AUTO");
        int cruise = first(p, auto, i -> v[i] >= atCruise, "never at 95 % of " + cruiseMps + " m/s");
        double cruiseAltM = cruiseAltitude(p, v, auto, disarm, atCruise);
        double startS = Double.isNaN(flightS) ? own(p, auto) : own(p, disarm) - flightS;

        int liftOff = auto;
        while (liftOff > 0 && p.get(liftOff - 1).altM() > LIFT_OFF_M) {
            liftOff--;
        }
        int top = first(p, liftOff, i -> p.get(i).altM() >= AT_CRUISE * cruiseAltM,
                "never climbed to its cruise altitude");

        int[] pass = new int[Math.max(0, waypoints.size() - 2)];
        int searchFrom = cruise;
        for (int k = 0; k < pass.length; k++) {
            pass[k] = closestApproach(p, searchFrom, disarm, waypoints.get(k + 1));
            searchFrom = pass[k];
        }
        List<FlightPhases.Turn> turns = new ArrayList<>();
        List<Double> cruiseS = new ArrayList<>();
        int legStart = cruise;
        for (int k = 0; k < pass.length; k++) {
            int from = pass[k];
            while (from > legStart && v[from] < atCruise) {
                from--;
            }
            // a short leg may never get back to cruise: its slow stretch is shared by the turns at its two ends
            int limit = k + 1 < pass.length ? pass[k + 1] : disarm - 1;
            int to = pass[k];
            while (to < limit && v[to] < atCruise) {
                to++;
            }
            if (to == limit && k + 1 < pass.length) {
                to = (pass[k] + pass[k + 1]) / 2;
            }
            double[] wp = waypoints.get(k + 1);
            cruiseS.add(own(p, from) - own(p, legStart));
            turns.add(new FlightPhases.Turn(own(p, to) - own(p, from),
                    p.get(pass[k]).horizontalDistanceM(wp[0], wp[1])));
            legStart = to;
        }
        int decel = disarm - 1;
        while (decel > legStart && v[decel] < atCruise) {
            decel--;
        }
        cruiseS.add(own(p, decel) - own(p, legStart));
        int stopped = first(p, decel, i -> v[i] < STOPPED_MPS, "never stopped");
        int touchdown = first(p, stopped, i -> p.get(i).altM() <= TOUCHDOWN_M, "never touched down");
        return new FlightPhases(own(p, top) - own(p, liftOff), own(p, cruise) - startS, cruiseS, turns,
                own(p, stopped) - own(p, decel), own(p, touchdown) - own(p, stopped),
                own(p, disarm) - own(p, touchdown), own(p, disarm) - startS);
    }

    /**
     * Per report, the horizontal speed flown about it: the distance between the first and the last report within
     * {@link #SPEED_WINDOW_S} of it on the vehicle's clock, over the time they span (0 where they span none), i.e.
     * the mean velocity's magnitude. Not the path along them: a copter that stops hard and drifts back (SITL does,
     * at up to 1.6 m/s) must read stopped as it turns round. In a turn the chord of 1 s reads a few 0.1 % short.
     */
    static double[] flownSpeeds(List<Point> p) {
        double[] v = new double[p.size()];
        int from = 0;
        int to = 0;
        for (int i = 0; i < p.size(); i++) {
            double t = own(p, i);
            while (own(p, from) < t - SPEED_WINDOW_S) {
                from++;
            }
            while (to + 1 < p.size() && own(p, to + 1) <= t + SPEED_WINDOW_S) {
                to++;
            }
            double spanS = own(p, to) - own(p, from);
            v[i] = spanS > 0 ? p.get(to).horizontalDistanceM(p.get(from)) / spanS : 0;
        }
        return v;
    }

    /** The median altitude while at cruise speed: the altitude the mission flies at. */
    private static double cruiseAltitude(List<Point> p, double[] v, int from, int to, double atCruise) {
        double[] alts = IntStream.range(from, to).filter(i -> v[i] >= atCruise)
                .mapToDouble(i -> p.get(i).altM()).toArray();
        Arrays.sort(alts);
        return alts[alts.length / 2];
    }

    /** The report closest to {@code wp} after {@code from}, once the track is {@link #PASSED_M} past it. */
    private static int closestApproach(List<Point> p, int from, int to, double[] wp) {
        int best = from;
        double bestM = Double.MAX_VALUE;
        for (int i = from; i < to; i++) {
            double d = p.get(i).horizontalDistanceM(wp[0], wp[1]);
            if (d < bestM) {
                bestM = d;
                best = i;
            } else if (d > bestM + PASSED_M) {
                break;
            }
        }
        return best;
    }

    private static double own(List<Point> p, int i) {
        return p.get(i).ownS();
    }

    /** The first report from {@code from} on that passes {@code test} (given its index). */
    private static int first(List<Point> p, int from, IntPredicate test, String missing) {
        for (int i = from; i < p.size(); i++) {
            if (test.test(i)) {
                return i;
            }
        }
        throw new IllegalArgumentException(missing);
    }
}
