package org.collisionsim.avoidance;

import org.collisionsim.api.UtmPoint;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * The engine's check for actual collisions (SPEC §8) on the drones' current positions (telemetry, not beacons):
 * a pair is a collision when closer than the collision distance horizontally and than the collision altitude
 * vertically. It also keeps the minimum 3D separation over the run, the figure that tells how close a protocol let
 * two drones come. Thread-safe.
 */
public final class CollisionCheck {

    /** Two drones (a < b) in collision at {@code atNanos}. */
    public record Collision(int droneA, int droneB, double horizontalM, double altitudeDiffM, long atNanos) {
    }

    /** The closest two drones (a < b) came, and when. */
    public record Separation(int droneA, int droneB, double distance3dM, long atNanos) {
    }

    private final double distanceM;
    private final double altitudeM;
    /** The closest any two drones came so far; null before two were seen together. */
    private Separation closest;
    /** Each drone's position at the previous check. */
    private final Map<Integer, UtmPoint> previous = new HashMap<>();

    public CollisionCheck(double collisionDistanceM, double collisionAltitudeM) {
        this.distanceM = collisionDistanceM;
        this.altitudeM = collisionAltitudeM;
    }

    /** Two drones closer than this (horizontally, within the altitude difference) collide. */
    public double distanceM() {
        return distanceM;
    }

    public static CollisionCheck of(MediumConfig config) {
        return new CollisionCheck(config.collisionDistanceM(), config.collisionAltitudeM());
    }

    /**
     * The pairs in collision since the previous check, ordered by drone ids; updates the minimum separations.
     * Between two checks each drone is taken to move in a straight line, and each pair is judged at its closest
     * approach: two drones closing at 20 m/s are within 5 m of each other for only half a second, less than a
     * check period.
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
                UtmPoint b0 = previous.getOrDefault(b, b1);
                Approach closestHorizontal = closest(a0, a1, b0, b1, false);
                if (closestHorizontal.horizontalM() < distanceM && Math.abs(closestHorizontal.dzM()) < altitudeM) {
                    out.add(new Collision(a, b, closestHorizontal.horizontalM(), Math.abs(closestHorizontal.dzM()),
                            nowNanos));
                }
                // a pair whose horizontal closest approach is no closer than the minimum so far cannot lower it
                // (its 3D distance is never below its horizontal one): with N drones most of the N² pairs stop here
                if (closest != null && closestHorizontal.horizontalM() >= closest.distance3dM()) {
                    continue;
                }
                Approach closest3d = closest(a0, a1, b0, b1, true);
                double d3 = Math.sqrt(closest3d.horizontalM() * closest3d.horizontalM() + closest3d.dzM() * closest3d.dzM());
                if (closest == null || d3 < closest.distance3dM()) {
                    closest = new Separation(a, b, d3, nowNanos);
                }
            }
        }
        previous.clear();
        previous.putAll(positions);
        return out;
    }

    /** Where two drones moving straight from (a0, b0) to (a1, b1) come closest: horizontally, or in 3D. */
    private record Approach(double horizontalM, double dzM) {
    }

    private static Approach closest(UtmPoint a0, UtmPoint a1, UtmPoint b0, UtmPoint b1, boolean withAltitude) {
        double rx = a0.eastingM() - b0.eastingM();
        double ry = a0.northingM() - b0.northingM();
        double rz = a0.altM() - b0.altM();
        double dx = (a1.eastingM() - b1.eastingM()) - rx;
        double dy = (a1.northingM() - b1.northingM()) - ry;
        double dz = (a1.altM() - b1.altM()) - rz;
        double dd = dx * dx + dy * dy + (withAltitude ? dz * dz : 0);
        double t = dd == 0 ? 1 : Math.max(0, Math.min(1, -(rx * dx + ry * dy + (withAltitude ? rz * dz : 0)) / dd));
        double x = rx + t * dx;
        double y = ry + t * dy;
        // not Math.hypot: its overflow care costs several times a square root, at values far from overflowing
        return new Approach(Math.sqrt(x * x + y * y), rz + t * dz);
    }

    /** The closest any two drones came over the run, if two were ever seen together. */
    public synchronized Optional<Separation> minimumSeparation() {
        return Optional.ofNullable(closest);
    }
}
