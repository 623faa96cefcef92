package org.collisionsim.avoidance;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.HashMap;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.TreeSet;
import org.collisionsim.api.UtmPoint;
import org.junit.jupiter.api.Test;

/**
 * The check on a swarm, where it judges only the pairs its grid finds near, against every pair judged by brute
 * force: the positions sampled 200 times along each interval. The same collisions, the same minima.
 */
class CollisionCheckSwarmTest {

    private static final double RADIUS_M = 5;
    private static final double HALF_HEIGHT_M = 20;
    private static final int SAMPLES = 200;

    @Test
    void aGridOfNearPairsFindsWhatEveryPairSampledAlongTheIntervalFinds() {
        SplittableRandom rng = new SplittableRandom(7);
        int n = 120;
        double[][] p = new double[n][3];
        double[][] v = new double[n][3];
        for (int i = 0; i < n; i++) {
            p[i] = new double[] {rng.nextDouble(0, 250), rng.nextDouble(0, 250), rng.nextDouble(10, 60)};
            double heading = rng.nextDouble(0, 2 * Math.PI);
            double speed = rng.nextDouble(3, 15) / 2; // metres per half-second check
            v[i] = new double[] {speed * Math.cos(heading), speed * Math.sin(heading), rng.nextDouble(-1, 1)};
        }
        CollisionCheck check = new CollisionCheck(RADIUS_M, HALF_HEIGHT_M);
        Map<Integer, UtmPoint> before = positions(p);
        check.check(before, 0);
        Sampled all = Sampled.of(before, before);
        double least3d = all.least3d;
        double leastHorizontal = all.leastHorizontal;
        int collisions = 0;
        for (int step = 1; step <= 40; step++) {
            for (int i = 0; i < n; i++) {
                for (int axis = 0; axis < 3; axis++) {
                    p[i][axis] += v[i][axis];
                }
                if (p[i][0] < 0 || p[i][0] > 250) {
                    v[i][0] = -v[i][0]; // kept in the box, so that pairs keep meeting
                }
                if (p[i][1] < 0 || p[i][1] > 250) {
                    v[i][1] = -v[i][1];
                }
            }
            Map<Integer, UtmPoint> after = positions(p);
            TreeSet<String> found = new TreeSet<>();
            check.check(after, step).forEach(c -> found.add(c.droneA() + "-" + c.droneB()));
            Sampled sampled = Sampled.of(before, after);
            assertThat(found).as("step %d", step).isEqualTo(sampled.collisions);
            collisions += found.size();
            least3d = Math.min(least3d, sampled.least3d);
            leastHorizontal = Math.min(leastHorizontal, sampled.leastHorizontal);
            assertThat(check.minimumSeparation().orElseThrow().distanceM()).as("step %d", step)
                    .isCloseTo(least3d, within(0.01));
            assertThat(check.minimumHorizontalSeparation().orElseThrow().distanceM()).as("step %d", step)
                    .isCloseTo(leastHorizontal, within(0.01));
            before = after;
        }
        assertThat(collisions).as("pairs met: the test tried the close ones too").isGreaterThan(20);
    }

    private static Map<Integer, UtmPoint> positions(double[][] p) {
        Map<Integer, UtmPoint> out = new HashMap<>();
        for (int i = 0; i < p.length; i++) {
            out.put(i + 1, new UtmPoint(725_000 + p[i][0], 4_373_000 + p[i][1], p[i][2], 30, false));
        }
        return out;
    }

    /**
     * Every pair over one interval, sampled: those inside each other's cylinder at some sample (none within 1 cm
     * of its edge here), the least 3D distance and the least horizontal one within the half-height.
     */
    private record Sampled(TreeSet<String> collisions, double least3d, double leastHorizontal) {

        static Sampled of(Map<Integer, UtmPoint> before, Map<Integer, UtmPoint> after) {
            TreeSet<String> collisions = new TreeSet<>();
            double least3d = Double.POSITIVE_INFINITY;
            double leastHorizontal = Double.POSITIVE_INFINITY;
            for (int a : before.keySet()) {
                for (int b : before.keySet()) {
                    if (a >= b) {
                        continue;
                    }
                    for (int s = 0; s <= SAMPLES; s++) {
                        double t = s / (double) SAMPLES;
                        double dx = lerp(before.get(a).eastingM(), after.get(a).eastingM(), t)
                                - lerp(before.get(b).eastingM(), after.get(b).eastingM(), t);
                        double dy = lerp(before.get(a).northingM(), after.get(a).northingM(), t)
                                - lerp(before.get(b).northingM(), after.get(b).northingM(), t);
                        double dz = lerp(before.get(a).altM(), after.get(a).altM(), t)
                                - lerp(before.get(b).altM(), after.get(b).altM(), t);
                        double h = Math.hypot(dx, dy);
                        least3d = Math.min(least3d, Math.sqrt(h * h + dz * dz));
                        if (Math.abs(dz) < HALF_HEIGHT_M) {
                            leastHorizontal = Math.min(leastHorizontal, h);
                            if (h < RADIUS_M) {
                                collisions.add(a + "-" + b);
                            }
                        }
                    }
                }
            }
            return new Sampled(collisions, least3d, leastHorizontal);
        }
    }

    private static double lerp(double from, double to, double t) {
        return from + (to - from) * t;
    }
}
