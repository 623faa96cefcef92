package org.collisionsim.fidelity;

import java.util.ArrayList;
import java.util.List;
import org.collisionsim.geo.Geodesy;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.report.TrackSample;

/**
 * One drone's track on its own clock, in a flat east-north frame around a chosen origin: what the phase splitter and
 * the path comparison read. The vehicle's clock comes from each report's time_boot_ms ({@link
 * TrackSample#vehicleTimeS()}); SITL stamps two or three consecutive reports with the same millisecond count, so each
 * report's own time is read from a straight line fitted to the reports within {@link #FIT_WINDOW_S} of it on the
 * simulation clock, which is finer. Without vehicle times (older folders) the simulation clock stands in.
 *
 * @param points the reports, in order
 */
public record FlightTrack(List<Point> points) {

    /** Half-width of the window of the clock fit, simulated seconds: long against SITL's steps, short against drift. */
    static final double FIT_WINDOW_S = 5.0;

    /**
     * One report.
     *
     * @param ownS  the vehicle's own clock, seconds
     * @param eastM east of the origin
     */
    public record Point(double ownS, double eastM, double northM, double altM, double speedMps, String mode,
                        boolean armed) {

        double horizontalDistanceM(double e, double n) {
            return Math.hypot(eastM - e, northM - n);
        }
    }

    public FlightTrack {
        points = List.copyOf(points);
    }

    /** The track of a results folder's drone-&lt;id&gt;.csv, positions around {@code origin}. */
    public static FlightTrack of(List<TrackSample> samples, GeoPoint origin) {
        double[] own = ownClock(samples);
        List<Point> out = new ArrayList<>(samples.size());
        for (int i = 0; i < samples.size(); i++) {
            TrackSample s = samples.get(i);
            double[] en = eastNorth(origin, s.latDeg(), s.lonDeg());
            out.add(new Point(own[i], en[0], en[1], s.relativeAltM(), s.groundSpeedMps(), s.mode(), s.armed()));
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
        int to = 0;
        for (int i = 0; i < samples.size(); i++) {
            double t = samples.get(i).timeS();
            double v = samples.get(i).vehicleTimeS();
            if (Double.isNaN(v)) {
                own[i] = t;
                continue;
            }
            while (samples.get(from).timeS() < t - FIT_WINDOW_S) {
                from++;
            }
            while (to < samples.size() && samples.get(to).timeS() <= t + FIT_WINDOW_S) {
                to++;
            }
            own[i] = fitAt(samples, from, to, t);
        }
        return own;
    }

    /** The least-squares line of vehicle time on simulated time over samples [from, to), read at {@code t}. */
    private static double fitAt(List<TrackSample> samples, int from, int to, double t) {
        double n = 0;
        double sx = 0;
        double sy = 0;
        double sxx = 0;
        double sxy = 0;
        for (int j = from; j < to; j++) {
            TrackSample s = samples.get(j);
            if (Double.isNaN(s.vehicleTimeS())) {
                continue;
            }
            double x = s.timeS() - t;
            n++;
            sx += x;
            sy += s.vehicleTimeS();
            sxx += x * x;
            sxy += x * s.vehicleTimeS();
        }
        double denominator = n * sxx - sx * sx;
        if (denominator <= 1e-12) {
            return sy / n;
        }
        double slope = (n * sxy - sx * sy) / denominator;
        return (sy - slope * sx) / n; // the line's value at x = 0, i.e. at t
    }
}
