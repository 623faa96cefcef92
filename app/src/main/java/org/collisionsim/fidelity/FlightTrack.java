package org.collisionsim.fidelity;

import java.util.ArrayList;
import java.util.List;
import org.collisionsim.geo.Geodesy;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.report.TrackSample;

/**
 * One drone's track on its own clock, in a flat east-north frame around a chosen origin: what the phase splitter and
 * the path comparison read. The vehicle's clock comes from each report's time_boot_ms ({@link
 * TrackSample#vehicleTimeS()}). SITL 3.5.7 reports its position at 10 Hz but moves time_boot_ms on only every 0.2 s,
 * so two reports share each count, a metre apart at cruise; the reports with one count share the step to the next
 * count evenly, in order. The simulation clock cannot time them: under load the run receives a second's reports in
 * one burst, at one instant. A row that repeats the last report (the recorder writes one per change of state, such
 * as a HEARTBEAT's mode) keeps its time. Without vehicle times (older folders) the simulation clock stands in.
 *
 * @param points the reports, in order
 */
public record FlightTrack(List<Point> points) {

    /**
     * One report.
     *
     * @param ownS  the vehicle's own clock, seconds
     * @param eastM east of the origin
     */
    public record Point(double ownS, double eastM, double northM, double altM, String mode, boolean armed) {

        double horizontalDistanceM(double e, double n) {
            return Math.hypot(eastM - e, northM - n);
        }

        double horizontalDistanceM(Point o) {
            return horizontalDistanceM(o.eastM, o.northM);
        }
    }

    public FlightTrack {
        points = List.copyOf(points);
    }

    /**
     * The track of a results folder's drone-&lt;id&gt;.csv, positions around {@code origin}. The reported speed is
     * not kept: the phases are cut on the speed flown between the positions ({@link PhaseSplitter}).
     */
    public static FlightTrack of(List<TrackSample> samples, GeoPoint origin) {
        double[] own = ownClock(samples);
        List<Point> out = new ArrayList<>(samples.size());
        for (int i = 0; i < samples.size(); i++) {
            TrackSample s = samples.get(i);
            double[] en = eastNorth(origin, s.latDeg(), s.lonDeg());
            out.add(new Point(own[i], en[0], en[1], s.relativeAltM(), s.mode(), s.armed()));
        }
        return new FlightTrack(out);
    }

    /** East and north of {@code origin}, metres, on the sphere's tangent plane (kilometres: negligible error). */
    static double[] eastNorth(GeoPoint origin, double latDeg, double lonDeg) {
        double r = Geodesy.EARTH_RADIUS_M;
        double east = Math.toRadians(lonDeg - origin.lonDeg()) * r * Math.cos(Math.toRadians(origin.latDeg()));
        double north = Math.toRadians(latDeg - origin.latDeg()) * r;
        return new double[] {east, north};
    }

    private static double[] ownClock(List<TrackSample> samples) {
        double[] own = new double[samples.size()];
        int from = 0;
        while (from < samples.size()) {
            double count = samples.get(from).vehicleTimeS();
            if (Double.isNaN(count)) {
                own[from] = samples.get(from).timeS();
                from++;
                continue;
            }
            int to = from;
            int k = -1;
            for (; to < samples.size() && samples.get(to).vehicleTimeS() == count; to++) {
                k += to > from && repeats(samples.get(to), samples.get(to - 1)) ? 0 : 1;
                own[to] = k; // the report's place among this count's, for now
            }
            // the last count's reports, with no next count to share, all read it
            double next = to < samples.size() && !Double.isNaN(samples.get(to).vehicleTimeS())
                    ? samples.get(to).vehicleTimeS() : count;
            double share = (next - count) / (k + 1);
            for (int i = from; i < to; i++) {
                own[i] = count + own[i] * share;
            }
            from = to;
        }
        return own;
    }

    /** Within one time_boot_ms count, the same report written again: its position and altitude unchanged. */
    private static boolean repeats(TrackSample s, TrackSample previous) {
        return s.latDeg() == previous.latDeg() && s.lonDeg() == previous.lonDeg()
                && s.relativeAltM() == previous.relativeAltM();
    }
}
