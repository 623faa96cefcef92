package org.collisionsim.protocol.thesis;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.Predicate;
import org.collisionsim.api.UtmPoint;

/**
 * Where the lower-priority drone must move so the higher one can pass (thesis annex V, with vectors: the
 * annex's slopes divide by zero on north–south or east–west routes).
 * <p>
 * For each segment P1P2 of the higher drone's remaining route, my position P projects at
 * {@code s = (P−P1)·(P2−P1)/|P2−P1|²}. The closest point of the segment is P1 + s·(P2−P1) with s clamped to
 * [0, 1]; for 0 ≤ s ≤ 1 that is the perpendicular foot of the annex, outside it a waypoint (so a drone on
 * the outer side of a turn is kept clear of the waypoint too). If it is nearer than the safe distance, P moves
 * directly away from it (along the perpendicular) to the safe distance plus a margin; exactly on the line it
 * moves to the left of the segment's direction. Moving off one segment may bring P onto another, so the scan
 * repeats, a bounded number of times.
 */
public final class SafePoint {

    /** Extra distance beyond the safe distance, so the point found is not on the boundary of a next check. */
    public static final double MARGIN_M = 0.5;

    private static final int ROUNDS_PER_SEGMENT = 3;
    /** The fallback search: rings this far apart... */
    static final double SEARCH_SPACING_M = 2.0;
    /** ...this many of them (out to 40 m)... */
    static final int SEARCH_RADII = 20;
    /** ...a candidate every this many degrees. */
    static final int SEARCH_STEP_DEG = 10;
    private static final double DEGENERATE_SQ = 1e-6;

    private final double safeDistanceM;
    private final double cornerCutM;

    public SafePoint(double safeDistanceM) {
        this(safeDistanceM, 0);
    }

    /**
     * Also clear of the shortcut a flight controller flies around each waypoint (MBCAP v2): the chord between
     * the points {@code cornerCutM} before and after each inner waypoint of the route; 0 for the route only.
     */
    public SafePoint(double safeDistanceM, double cornerCutM) {
        if (!(safeDistanceM > 0)) {
            throw new IllegalArgumentException("safe distance must be positive, got " + safeDistanceM);
        }
        if (!(cornerCutM >= 0)) {
            throw new IllegalArgumentException("corner cut must be >= 0, got " + cornerCutM);
        }
        this.safeDistanceM = safeDistanceM;
        this.cornerCutM = cornerCutM;
    }

    /** Whether P is nearer than the safe distance to any segment of the route (transitions 5 and 6). */
    public boolean isOnRoute(UtmPoint p, List<UtmPoint> route) {
        return isOnAnyRoute(p, List.of(route));
    }

    /**
     * The route with every corner's chord added: A, W, B becomes A, W1, W, W2, W1, W2, B, whose segments are
     * the route's and the chord W1W2 (twice, which changes no distance).
     */
    List<UtmPoint> withCorners(List<UtmPoint> route) {
        if (cornerCutM == 0 || route.size() < 3) {
            return route;
        }
        List<UtmPoint> out = new ArrayList<>();
        out.add(route.get(0));
        for (int k = 1; k + 1 < route.size(); k++) {
            UtmPoint w = route.get(k);
            UtmPoint before = toward(w, route.get(k - 1));
            UtmPoint after = toward(w, route.get(k + 1));
            out.addAll(List.of(before, w, after, before, after));
        }
        out.add(route.get(route.size() - 1));
        return out;
    }

    /**
     * (x, y), or where it must go first when it lies in the pocket between a corner's chord and its waypoint:
     * across the chord, away from the waypoint, to the safe distance (pushed off one line at a time it would
     * bounce between the chord and the two legs).
     */
    private double[] outOfCorners(double x, double y, List<UtmPoint> route) {
        for (int k = 1; cornerCutM > 0 && k + 1 < route.size(); k++) {
            UtmPoint w = route.get(k);
            UtmPoint a = toward(w, route.get(k - 1));
            UtmPoint b = toward(w, route.get(k + 1));
            if (inside(x, y, a, w, b)) {
                double mx = (a.eastingM() + b.eastingM()) / 2;
                double my = (a.northingM() + b.northingM()) / 2;
                double ux = mx - w.eastingM();
                double uy = my - w.northingM();
                double len = Math.hypot(ux, uy);
                if (len > 1e-9) {
                    double target = safeDistanceM + MARGIN_M;
                    return new double[] {mx + ux / len * target, my + uy / len * target};
                }
            }
        }
        return new double[] {x, y};
    }

    private static boolean inside(double x, double y, UtmPoint a, UtmPoint b, UtmPoint c) {
        double d1 = cross(x, y, a, b);
        double d2 = cross(x, y, b, c);
        double d3 = cross(x, y, c, a);
        return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
    }

    private static double cross(double x, double y, UtmPoint a, UtmPoint b) {
        return (b.eastingM() - a.eastingM()) * (y - a.northingM())
                - (b.northingM() - a.northingM()) * (x - a.eastingM());
    }

    /** The point cornerCutM from w toward p (p itself when nearer). */
    private UtmPoint toward(UtmPoint w, UtmPoint p) {
        double d = w.horizontalDistanceM(p);
        double f = d <= cornerCutM ? 1 : cornerCutM / d;
        return new UtmPoint(w.eastingM() + f * (p.eastingM() - w.eastingM()),
                w.northingM() + f * (p.northingM() - w.northingM()), w.altM(), w.zone(), w.south());
    }

    /**
     * A point clear of every segment of the route, P itself if it already is, or empty if none was found within
     * the bounded number of moves (the caller then keeps standing still). Altitude and zone are P's.
     */
    public Optional<UtmPoint> find(UtmPoint p, List<UtmPoint> route) {
        return findClearOfAll(p, List.of(route));
    }

    /**
     * A point clear of every segment of every route at once (a drone on the routes of several higher drones moves
     * off all of them: moved off one only, it stayed in the way of the other), as {@link #find}.
     */
    public Optional<UtmPoint> findClearOfAll(UtmPoint p, List<List<UtmPoint>> routes) {
        return pushedOff(p, routes, segments(routes));
    }

    /**
     * A point clear of every route that {@code acceptable} accepts (the way there is clear of other drones): the
     * point {@link #findClearOfAll} gives if it is accepted, else the nearest accepted one clear of every route on
     * rings around P, 2 m apart out to {@link #SEARCH_RADII} rings, every {@link #SEARCH_STEP_DEG} degrees. Pushed
     * off one segment at a time, a point between routes crossing at a narrow angle bounced between them, and the
     * one side the push chooses could be blocked by a hovering third drone while the other side was free: the
     * lower drone then stayed on the route and the higher one waited for it until the deadlock timeout.
     */
    public Optional<UtmPoint> findClearOfAll(UtmPoint p, List<List<UtmPoint>> routes, Predicate<UtmPoint> acceptable) {
        List<UtmPoint[]> segments = segments(routes);
        Optional<UtmPoint> pushed = pushedOff(p, routes, segments);
        if (pushed.isPresent() && acceptable.test(pushed.get())) {
            return pushed;
        }
        for (int ring = 1; ring <= SEARCH_RADII; ring++) {
            double r = ring * SEARCH_SPACING_M;
            for (int deg = 0; deg < 360; deg += SEARCH_STEP_DEG) {
                double x = p.eastingM() + r * Math.cos(Math.toRadians(deg));
                double y = p.northingM() + r * Math.sin(Math.toRadians(deg));
                UtmPoint q = new UtmPoint(x, y, p.altM(), p.zone(), p.south());
                if (clearBy(x, y, segments, safeDistanceM + MARGIN_M) && acceptable.test(q)) {
                    return Optional.of(q);
                }
            }
        }
        return Optional.empty();
    }

    private Optional<UtmPoint> pushedOff(UtmPoint p, List<List<UtmPoint>> routes, List<UtmPoint[]> segments) {
        double x = p.eastingM();
        double y = p.northingM();
        for (List<UtmPoint> original : routes) {
            double[] start = outOfCorners(x, y, original);
            x = start[0];
            y = start[1];
        }
        int rounds = ROUNDS_PER_SEGMENT * Math.max(1, segments.size() + 1);
        for (int round = 0; round <= rounds; round++) {
            int k = firstViolation(x, y, segments);
            if (k < 0) {
                return Optional.of(new UtmPoint(x, y, p.altM(), p.zone(), p.south()));
            }
            if (round == rounds) {
                break;
            }
            UtmPoint a = segments.get(k)[0];
            UtmPoint b = segments.get(k)[1];
            double dx = b.eastingM() - a.eastingM();
            double dy = b.northingM() - a.northingM();
            double len2 = dx * dx + dy * dy;
            double s = clamp01(((x - a.eastingM()) * dx + (y - a.northingM()) * dy) / len2);
            double cx = a.eastingM() + s * dx;
            double cy = a.northingM() + s * dy;
            double ux = x - cx;
            double uy = y - cy;
            double dist = Math.hypot(ux, uy);
            if (dist < 1e-9) {
                // Exactly on the line: no side of my own, take the left of the route's direction.
                double len = Math.sqrt(len2);
                ux = -dy / len;
                uy = dx / len;
            } else {
                ux /= dist;
                uy /= dist;
            }
            double target = safeDistanceM + MARGIN_M;
            x = cx + ux * target;
            y = cy + uy * target;
        }
        return Optional.empty();
    }

    /** Whether P is nearer than the safe distance to any segment of any of the routes. */
    public boolean isOnAnyRoute(UtmPoint p, List<List<UtmPoint>> routes) {
        return firstViolation(p.eastingM(), p.northingM(), segments(routes)) >= 0;
    }

    /** The non-degenerate segments of the routes, corners' chords included. */
    private List<UtmPoint[]> segments(List<List<UtmPoint>> routes) {
        List<UtmPoint[]> out = new ArrayList<>();
        for (List<UtmPoint> original : routes) {
            List<UtmPoint> route = withCorners(original);
            for (int k = 0; k + 1 < route.size(); k++) {
                UtmPoint a = route.get(k);
                UtmPoint b = route.get(k + 1);
                if (a.horizontalDistanceM(b) * a.horizontalDistanceM(b) >= DEGENERATE_SQ) {
                    out.add(new UtmPoint[] {a, b});
                }
            }
        }
        return out;
    }

    private boolean clearBy(double x, double y, List<UtmPoint[]> segments, double distanceM) {
        return firstWithin(x, y, segments, distanceM) < 0;
    }

    /** Index of the first segment nearer than the safe distance to (x, y), or -1. */
    private int firstViolation(double x, double y, List<UtmPoint[]> segments) {
        return firstWithin(x, y, segments, safeDistanceM);
    }

    private static int firstWithin(double x, double y, List<UtmPoint[]> segments, double distanceM) {
        double safeSq = distanceM * distanceM;
        for (int k = 0; k < segments.size(); k++) {
            UtmPoint a = segments.get(k)[0];
            UtmPoint b = segments.get(k)[1];
            double dx = b.eastingM() - a.eastingM();
            double dy = b.northingM() - a.northingM();
            double len2 = dx * dx + dy * dy;
            double s = clamp01(((x - a.eastingM()) * dx + (y - a.northingM()) * dy) / len2);
            double ex = x - (a.eastingM() + s * dx);
            double ey = y - (a.northingM() + s * dy);
            if (ex * ex + ey * ey < safeSq) {
                return k;
            }
        }
        return -1;
    }

    private static double clamp01(double s) {
        return s < 0 ? 0 : (s > 1 ? 1 : s);
    }
}
