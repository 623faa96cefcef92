package org.collisionsim.fidelity;

import java.util.List;
import org.collisionsim.fidelity.FlightTrack.Point;

/**
 * The largest horizontal distance between two flights of one mission at equal time since each entered AUTO, on each
 * vehicle's own clock, up to the first disarm of either: how far apart the emulated and the real copter are when
 * the protocol compares their predicted positions.
 *
 * @param largestM     the distance
 * @param atSinceAutoS when it was largest
 */
public record PathError(double largestM, double atSinceAutoS) {

    public static PathError between(FlightTrack a, FlightTrack b) {
        List<Point> pa = flight(a);
        List<Point> pb = flight(b);
        double a0 = pa.get(0).ownS();
        double b0 = pb.get(0).ownS();
        double endS = Math.min(pa.get(pa.size() - 1).ownS() - a0, pb.get(pb.size() - 1).ownS() - b0);
        double largest = 0;
        double at = 0;
        int j = 0;
        for (Point x : pa) {
            double since = x.ownS() - a0;
            if (since > endS) {
                break;
            }
            while (j + 2 < pb.size() && pb.get(j + 1).ownS() - b0 <= since) {
                j++;
            }
            Point y0 = pb.get(j);
            Point y1 = pb.get(Math.min(j + 1, pb.size() - 1));
            double span = y1.ownS() - y0.ownS();
            double f = span <= 0 ? 0 : Math.max(0, Math.min(1, (since - (y0.ownS() - b0)) / span));
            double e = y0.eastM() + f * (y1.eastM() - y0.eastM());
            double n = y0.northM() + f * (y1.northM() - y0.northM());
            double d = x.horizontalDistanceM(e, n);
            if (d > largest) {
                largest = d;
                at = since;
            }
        }
        return new PathError(largest, at);
    }

    /** The reports from the first in AUTO to the first disarmed after it. */
    private static List<Point> flight(FlightTrack t) {
        List<Point> p = t.points();
        int from = 0;
        while (from < p.size() && !"AUTO".equals(p.get(from).mode())) {
            from++;
        }
        int to = from;
        while (to < p.size() && p.get(to).armed()) {
            to++;
        }
        if (to - from < 2) {
            throw new IllegalArgumentException("no flight in AUTO in the track");
        }
        return p.subList(from, Math.min(to + 1, p.size()));
    }
}
