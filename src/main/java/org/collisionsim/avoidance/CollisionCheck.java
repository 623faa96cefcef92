package org.collisionsim.avoidance;

import org.collisionsim.geo.UtmPoint;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * The Broker's check for actual collisions (SPEC §8) on the drones' current positions (telemetry, not beacons):
 * a pair is a collision when closer than the collision distance horizontally and than the collision altitude
 * vertically. It also keeps the minimum 3D separation of every pair over the run, the figure that tells how
 * close a protocol let two drones come. Thread-safe.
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
    /** A prime above any drone id (they are 16-bit on the wire): keys stay unique and spread over the buckets. */
    private static final long PAIR_KEY_BASE = 1_000_003;

    private final Map<Long, Separation> closest = new HashMap<>();

    public CollisionCheck(double collisionDistanceM, double collisionAltitudeM) {
        this.distanceM = collisionDistanceM;
        this.altitudeM = collisionAltitudeM;
    }

    public static CollisionCheck of(ProtocolConfig config) {
        return new CollisionCheck(config.collisionDistanceM(), config.collisionAltitudeM());
    }

    /** The pairs in collision now, ordered by drone ids; updates the minimum separations. */
    public synchronized List<Collision> check(Map<Integer, UtmPoint> positions, long nowNanos) {
        List<Map.Entry<Integer, UtmPoint>> drones = new ArrayList<>(positions.entrySet());
        drones.sort(Map.Entry.comparingByKey());
        List<Collision> out = new ArrayList<>();
        for (int i = 0; i < drones.size(); i++) {
            UtmPoint p = drones.get(i).getValue();
            int a = drones.get(i).getKey();
            for (int j = i + 1; j < drones.size(); j++) {
                UtmPoint q = drones.get(j).getValue();
                int b = drones.get(j).getKey();
                double h = p.horizontalDistanceM(q);
                double dz = Math.abs(p.altM() - q.altM());
                if (h < distanceM && dz < altitudeM) {
                    out.add(new Collision(a, b, h, dz, nowNanos));
                }
                double d3 = Math.sqrt(h * h + dz * dz);
                // not a << 32 | b: Long hashes that to a ^ b, and hundreds of drones overfill a few buckets
                long key = (long) a * PAIR_KEY_BASE + b;
                Separation before = closest.get(key);
                if (before == null || d3 < before.distance3dM()) {
                    closest.put(key, new Separation(a, b, d3, nowNanos));
                }
            }
        }
        return out;
    }

    /** The minimum separation of every pair seen together, ordered by drone ids. */
    public synchronized List<Separation> minimumSeparations() {
        List<Separation> out = new ArrayList<>(closest.values());
        out.sort(Comparator.comparingInt(Separation::droneA).thenComparingInt(Separation::droneB));
        return out;
    }

    /** The closest any two drones came over the run, if two were ever seen together. */
    public synchronized Optional<Separation> minimumSeparation() {
        return closest.values().stream().min(Comparator.comparingDouble(Separation::distance3dM));
    }
}
