package org.collisionsim.avoidance;

import org.collisionsim.api.UtmPoint;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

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
     */
    public synchronized List<Collision> check(Map<Integer, UtmPoint> positions, long nowNanos) {
        List<Map.Entry<Integer, UtmPoint>> drones = new ArrayList<>(positions.entrySet());
        drones.sort(Map.Entry.comparingByKey());
        List<Collision> out = new ArrayList<>();
        for (int i = 0; i < drones.size(); i++) {
            int a = drones.get(i).getKey();
            UtmPoint a1 = drones.get(i).getValue();
            UtmPoint a0 = previous.getOrDefault(a, a1);
            for (int j = i + 1; j < drones.size(); j++) {
                int b = drones.get(j).getKey();
                UtmPoint b1 = drones.get(j).getValue();
                Relative rel = Relative.of(a0, a1, previous.getOrDefault(b, b1), b1);
                double tH = rel.closestHorizontalT();
                double hM = Math.sqrt(rel.horizontal2(tH));
                // every measure below is at least the unrestricted horizontal closest approach: with N drones
                // most of the N² pairs are far apart and stop here
                if (hM >= radiusM && !below(hM, closestHorizontal) && !below(hM, closest)) {
                    continue;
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
        }
        previous.clear();
        previous.putAll(positions);
        return out;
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
