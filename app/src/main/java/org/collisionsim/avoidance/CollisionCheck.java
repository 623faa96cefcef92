package org.collisionsim.avoidance;

import org.collisionsim.api.UtmPoint;
import org.collisionsim.geo.Grid;

import java.util.ArrayList;
import java.util.BitSet;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;

/**
 * The engine's check for actual collisions (SPEC §8) on the drones' current positions (telemetry, not beacons).
 * Each drone's collision volume is a vertical cylinder around it, of radius {@code collision.distanceM} and
 * half-height {@code collision.altitudeM}: a pair collides when one drone is inside the other's cylinder, that is,
 * closer than the radius horizontally while closer than the half-height vertically (the thesis' horizontal distance
 * and altitude thresholds). It also keeps how close the drones came over the run: in 3D, horizontally among pairs
 * within the half-height, and vertically among pairs within the radius. Thread-safe.
 */
public final class CollisionCheck {

    /** Two drones (a < b) in collision at {@code atNanos}, with their horizontal and vertical separation then. */
    public record Collision(int droneA, int droneB, double horizontalM, double verticalM, long atNanos) {
    }

    /** The closest two drones (a < b) came by some measure, and when. */
    public record Separation(int droneA, int droneB, double distanceM, long atNanos) {
    }

    private final double radiusM;
    private final double halfHeightM;
    /** The closest any two drones came so far in 3D; null before two were seen together. */
    private Separation closest;
    /** The least horizontal separation of two drones within the half-height; null before any were. */
    private Separation closestHorizontal;
    /** The least vertical separation of two drones within the radius; null before any were. */
    private Separation closestVertical;
    /** Each drone's position at the previous check. */
    private final Map<Integer, UtmPoint> previous = new HashMap<>();

    public CollisionCheck(double radiusM, double halfHeightM) {
        this.radiusM = radiusM;
        this.halfHeightM = halfHeightM;
    }

    /** The cylinder's radius: two drones closer than this horizontally, within the half-height, collide. */
    public double distanceM() {
        return radiusM;
    }

    public static CollisionCheck of(MediumConfig config) {
        return new CollisionCheck(config.collisionDistanceM(), config.collisionAltitudeM());
    }

    /**
     * The pairs in collision since the previous check, ordered by drone ids; updates the minimum separations.
     * Between two checks each drone is taken to move in a straight line, and each pair is judged over the whole
     * interval: two drones closing at 20 m/s are within 5 m of each other for only half a second, less than a
     * check period, and a drone climbing past another may be within the half-height only part of the way.
     *
     * <p>Only pairs that can matter are judged: once every measure has a value, a pair whose paths since the
     * previous check stay at least {@link #reachM()} apart horizontally can neither collide nor lower a minimum.
     * Such a pair ends the interval within the reach plus both paths' lengths of each other, so a {@link Grid} of
     * cells that wide finds the others: a check costs about N plus the close pairs, not N². The pairs it does judge
     * are judged in the same order as all of them would be, so the results are the same.
     */
    public synchronized List<Collision> check(Map<Integer, UtmPoint> positions, long nowNanos) {
        int n = positions.size();
        int[] ids = new int[n];
        UtmPoint[] from = new UtmPoint[n];
        UtmPoint[] to = new UtmPoint[n];
        int k = 0;
        for (Map.Entry<Integer, UtmPoint> e : new TreeMap<>(positions).entrySet()) {
            ids[k] = e.getKey();
            to[k] = e.getValue();
            from[k] = previous.getOrDefault(e.getKey(), e.getValue());
            k++;
        }
        List<Collision> out = new ArrayList<>();
        double reachM = reachM();
        if (Double.isInfinite(reachM)) {
            for (int a = 0; a < n; a++) {
                for (int b = a + 1; b < n; b++) {
                    judge(ids, from, to, a, b, nowNanos, out);
                }
            }
        } else {
            double longestPathM = 0;
            for (int a = 0; a < n; a++) {
                longestPathM = Math.max(longestPathM, from[a].horizontalDistanceM(to[a]));
            }
            Grid grid = new Grid(n, reachM + 2 * longestPathM);
            for (int a = 0; a < n; a++) {
                grid.move(a, to[a].eastingM(), to[a].northingM());
            }
            BitSet later = new BitSet(n); // the later drones near a, in index order; emptied as they are judged
            for (int a = 0; a < n; a++) {
                int first = a;
                grid.near(to[a].eastingM(), to[a].northingM(), b -> {
                    if (b > first) {
                        later.set(b);
                    }
                });
                for (int b = later.nextSetBit(0); b >= 0; b = later.nextSetBit(b + 1)) {
                    later.clear(b);
                    judge(ids, from, to, a, b, nowNanos, out);
                }
            }
        }
        previous.clear();
        previous.putAll(positions);
        return out;
    }

    /**
     * The horizontal distance from which on a pair is not judged: the largest of the radius and the minima so far,
     * as the judging below skips any pair farther apart than all three; infinite while a minimum has no value.
     */
    private double reachM() {
        if (closest == null || closestHorizontal == null) {
            return Double.POSITIVE_INFINITY;
        }
        return Math.max(radiusM, Math.max(closest.distanceM(), closestHorizontal.distanceM()));
    }

    /** Judges the pair of the drones at indices a < b over the interval. */
    private void judge(int[] ids, UtmPoint[] from, UtmPoint[] to, int ai, int bi, long nowNanos,
                       List<Collision> out) {
        int a = ids[ai];
        int b = ids[bi];
        Relative rel = Relative.of(from[ai], to[ai], from[bi], to[bi]);
        double tH = rel.closestHorizontalT();
        double hM = Math.sqrt(rel.horizontal2(tH));
        // every measure below is at least the unrestricted horizontal closest approach: with N drones most of
        // the pairs are far apart and stop here
        if (hM >= radiusM && !below(hM, closestHorizontal) && !below(hM, closest)) {
            return;
        }
        double[] band = rel.withinHalfHeight(halfHeightM);
        if (band != null) {
            double t = Math.max(band[0], Math.min(band[1], tH));
            double hBandM = Math.sqrt(rel.horizontal2(t));
            if (hBandM < radiusM) {
                out.add(new Collision(a, b, hBandM, Math.abs(rel.dz(t)), nowNanos));
            }
            if (below(hBandM, closestHorizontal)) {
                closestHorizontal = new Separation(a, b, hBandM, nowNanos);
            }
        }
        if (hM < radiusM) {
            double vM = rel.leastVerticalWithinRadius(radiusM);
            if (below(vM, closestVertical)) {
                closestVertical = new Separation(a, b, vM, nowNanos);
            }
        }
        // its 3D distance is never below its horizontal one
        if (below(hM, closest)) {
            double d3 = rel.closest3dM();
            if (below(d3, closest)) {
                closest = new Separation(a, b, d3, nowNanos);
            }
        }
    }

    private static boolean below(double m, Separation least) {
        return least == null || m < least.distanceM();
    }

    /**
     * Drone a relative to drone b over the interval from the previous check (t = 0) to this one (t = 1), both moving
     * straight: at t, (rx, ry, rz) + t·(dx, dy, dz).
     */
    private record Relative(double rx, double ry, double rz, double dx, double dy, double dz) {

        static Relative of(UtmPoint a0, UtmPoint a1, UtmPoint b0, UtmPoint b1) {
            double rx = a0.eastingM() - b0.eastingM();
            double ry = a0.northingM() - b0.northingM();
            double rz = a0.altM() - b0.altM();
            return new Relative(rx, ry, rz, (a1.eastingM() - b1.eastingM()) - rx,
                    (a1.northingM() - b1.northingM()) - ry, (a1.altM() - b1.altM()) - rz);
        }

        /** When in [0, 1] they are closest horizontally (1 when their horizontal distance does not change). */
        double closestHorizontalT() {
            double dd = dx * dx + dy * dy;
            return dd == 0 ? 1 : clamp01(-(rx * dx + ry * dy) / dd);
        }

        /** The square of their horizontal distance at t (not Math.hypot: its overflow care costs several roots). */
        double horizontal2(double t) {
            double x = rx + t * dx;
            double y = ry + t * dy;
            return x * x + y * y;
        }

        double dz(double t) {
            return rz + t * dz;
        }

        /** Their 3D distance where they come closest in [0, 1]. */
        double closest3dM() {
            double dd = dx * dx + dy * dy + dz * dz;
            double t = dd == 0 ? 1 : clamp01(-(rx * dx + ry * dy + rz * dz) / dd);
            double z = dz(t);
            return Math.sqrt(horizontal2(t) + z * z);
        }

        /** The part [from, to] of [0, 1] where they are closer than {@code halfHeightM} vertically, or null. */
        double[] withinHalfHeight(double halfHeightM) {
            if (dz == 0) {
                return Math.abs(rz) < halfHeightM ? new double[] {0, 1} : null;
            }
            double t1 = (-halfHeightM - rz) / dz;
            double t2 = (halfHeightM - rz) / dz;
            double from = Math.max(0, Math.min(t1, t2));
            double to = Math.min(1, Math.max(t1, t2));
            // the bounds themselves are at the half-height exactly, outside: an empty or one-point part is none
            return from < to ? new double[] {from, to} : null;
        }

        /**
         * The least vertical distance over the part of [0, 1] where they are closer than {@code radiusM}
         * horizontally; called only when they are, somewhere in [0, 1].
         */
        double leastVerticalWithinRadius(double radiusM) {
            double dd = dx * dx + dy * dy;
            double from = 0;
            double to = 1;
            if (dd > 0) {
                double half = rx * dx + ry * dy;
                double root = Math.sqrt(Math.max(0, half * half - dd * (rx * rx + ry * ry - radiusM * radiusM)));
                from = clamp01((-half - root) / dd);
                to = clamp01((-half + root) / dd);
            }
            double zFrom = dz(from);
            double zTo = dz(to);
            // the vertical distance is linear in t: zero if it changes sign, else least at an end
            return zFrom * zTo <= 0 ? 0 : Math.min(Math.abs(zFrom), Math.abs(zTo));
        }

        private static double clamp01(double t) {
            return Math.max(0, Math.min(1, t));
        }
    }

    /** The closest any two drones came over the run in 3D, if two were ever seen together. */
    public synchronized Optional<Separation> minimumSeparation() {
        return Optional.ofNullable(closest);
    }

    /** The least horizontal separation of two drones closer than the half-height vertically, if any ever were. */
    public synchronized Optional<Separation> minimumHorizontalSeparation() {
        return Optional.ofNullable(closestHorizontal);
    }

    /** The least vertical separation of two drones closer than the radius horizontally, if any ever were. */
    public synchronized Optional<Separation> minimumVerticalSeparation() {
        return Optional.ofNullable(closestVertical);
    }
}
