package org.collisionsim.protocol.orca;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.collisionsim.protocol.orca.Orca.HalfPlane;
import org.collisionsim.protocol.orca.Orca.Vec;
import org.junit.jupiter.api.Test;

/** The ORCA geometry: half-planes, the 2-D program and its 3-D fallback. */
class OrcaTest {

    private static final double TAU = 5;
    private static final double STEP = 0.2;

    @Test
    void twoDronesHeadOnGetSymmetricSidewaysHalfPlanes() {
        Vec a = new Vec(0, 0);
        Vec b = new Vec(0, 50);
        Vec va = new Vec(0, 10);
        Vec vb = new Vec(0, -10);
        HalfPlane forA = Orca.halfPlane(b.minus(a), va, vb, 8, TAU, STEP, 0.5);
        HalfPlane forB = Orca.halfPlane(a.minus(b), vb, va, 8, TAU, STEP, 0.5);

        // each is the other turned half a circle: opposite directions, and each moves its own drone by half of the
        // same change of relative velocity, in opposite senses
        assertThat(forA.direction().x()).isCloseTo(-forB.direction().x(), within(1e-9));
        assertThat(forA.direction().y()).isCloseTo(-forB.direction().y(), within(1e-9));
        Vec shiftA = forA.point().minus(va);
        Vec shiftB = forB.point().minus(vb);
        assertThat(shiftA.x()).isCloseTo(-shiftB.x(), within(1e-9));
        assertThat(shiftA.y()).isCloseTo(-shiftB.y(), within(1e-9));
        // on a collision course, so the current velocities are refused
        assertThat(forA.allows(va)).isFalse();
        assertThat(forB.allows(vb)).isFalse();

        Vec chosenA = Orca.solve(List.of(forA), 10, va);
        Vec chosenB = Orca.solve(List.of(forB), 10, vb);
        assertThat(chosenA.x()).as("A turns sideways").isGreaterThan(0.5);
        assertThat(chosenB.x()).as("B the other way").isCloseTo(-chosenA.x(), within(1e-9));
        assertThat(chosenB.y()).isCloseTo(-chosenA.y(), within(1e-9));
        assertThat(forA.allows(chosenA)).isTrue();
        assertThat(forB.allows(chosenB)).isTrue();
        // with both new velocities the relative velocity clears the combined radius within the horizon
        assertThat(closestApproach(b.minus(a), chosenA.minus(chosenB), TAU)).isGreaterThanOrEqualTo(8 - 1e-6);
    }

    @Test
    void aNeighbourWhoseCourseIsClearDoesNotConstrain() {
        // parallel, 30 m apart, same velocity: the preferred velocity is allowed
        HalfPlane h = Orca.halfPlane(new Vec(30, 0), new Vec(0, 10), new Vec(0, 10), 8, TAU, STEP, 0.5);
        assertThat(h.allows(new Vec(0, 10))).isTrue();
        assertThat(Orca.solve(List.of(h), 10, new Vec(0, 10))).isEqualTo(new Vec(0, 10));
    }

    @Test
    void overlappingDronesArePushedApartWithinOneStep() {
        HalfPlane h = Orca.halfPlane(new Vec(3, 0), Vec.ZERO, Vec.ZERO, 8, TAU, STEP, 0.5);
        assertThat(h.allows(Vec.ZERO)).isFalse();
        Vec v = Orca.solve(List.of(h), 20, Vec.ZERO);
        assertThat(v.x()).as("away from the neighbour to the east").isLessThan(0);
        // half of the (8 - 3) m gap in one 0.2 s step
        assertThat(v.x()).isCloseTo(-(8 - 3) / STEP / 2, within(1e-9));
    }

    @Test
    void theProgramReturnsThePreferredVelocityWhenNothingConstrainsIt() {
        Vec preferred = new Vec(3, -4);
        assertThat(Orca.solve(List.of(), 10, preferred)).isEqualTo(preferred);
        HalfPlane loose = new HalfPlane(new Vec(0, -20), new Vec(1, 0)); // y >= -20
        assertThat(Orca.solve(List.of(loose), 10, preferred)).isEqualTo(preferred);
        // too fast: clipped to the speed disc
        Vec clipped = Orca.solve(List.of(), 2.5, preferred);
        assertThat(clipped.length()).isCloseTo(2.5, within(1e-9));
        assertThat(clipped.x() / clipped.y()).isCloseTo(-0.75, within(1e-9));
    }

    @Test
    void theProgramMeetsEveryHalfPlaneAndIsOptimal() {
        Random random = new Random(7);
        for (int trial = 0; trial < 500; trial++) {
            double max = 2 + 10 * random.nextDouble();
            Vec inside = new Vec((random.nextDouble() - 0.5) * max, (random.nextDouble() - 0.5) * max);
            List<HalfPlane> planes = new ArrayList<>();
            int n = 1 + random.nextInt(6);
            for (int i = 0; i < n; i++) {
                double angle = 2 * Math.PI * random.nextDouble();
                Vec d = new Vec(Math.cos(angle), Math.sin(angle));
                Vec left = new Vec(-d.y(), d.x());
                // a line that keeps the point 'inside' allowed
                planes.add(new HalfPlane(inside.minus(left.times(random.nextDouble() * max)), d));
            }
            Vec preferred = new Vec((random.nextDouble() - 0.5) * 4 * max, (random.nextDouble() - 0.5) * 4 * max);
            Vec v = Orca.solve(planes, max, preferred);
            assertThat(v.length()).isLessThanOrEqualTo(max + 1e-6);
            for (HalfPlane h : planes) {
                assertThat(h.violation(v)).as("trial %d", trial).isLessThanOrEqualTo(1e-6);
            }
            // no feasible point of a grid is closer to the preferred velocity
            double best = v.minus(preferred).length();
            for (double x = -max; x <= max; x += max / 40) {
                for (double y = -max; y <= max; y += max / 40) {
                    Vec g = new Vec(x, y);
                    if (g.length() <= max && Orca.feasible(planes, g)) {
                        assertThat(g.minus(preferred).length()).as("trial %d", trial)
                                .isGreaterThanOrEqualTo(best - 1e-6);
                    }
                }
            }
        }
    }

    @Test
    void infeasibleHalfPlanesFallBackToTheLeastViolation() {
        // y >= 1 and y <= -1 leave nothing: the least worst violation is y = 0, 1 m/s for each
        List<HalfPlane> planes = List.of(new HalfPlane(new Vec(0, 1), new Vec(1, 0)),
                new HalfPlane(new Vec(0, -1), new Vec(-1, 0)));
        Vec[] out = {Vec.ZERO};
        assertThat(Orca.program2(planes, 10, new Vec(0, 5), false, out)).isLessThan(planes.size());
        Vec v = Orca.solve(planes, 10, new Vec(0, 5));
        assertThat(v.y()).isCloseTo(0, within(1e-6));
        assertThat(v.length()).isLessThanOrEqualTo(10 + 1e-9);
        for (HalfPlane h : planes) {
            assertThat(h.violation(v)).isCloseTo(1, within(1e-6));
        }
    }

    @Test
    void theFallbackBalancesThreeDronesClosingInOnOne() {
        // three half-planes whose allowed sides do not meet within the disc: x >= 2, and two at 120 degrees
        List<HalfPlane> planes = new ArrayList<>();
        for (int k = 0; k < 3; k++) {
            double a = 2 * Math.PI * k / 3;
            Vec normal = new Vec(Math.cos(a), Math.sin(a));
            planes.add(new HalfPlane(normal.times(2), new Vec(normal.y(), -normal.x())));
        }
        Vec v = Orca.solve(planes, 10, new Vec(4, 4));
        for (HalfPlane h : planes) {
            assertThat(h.violation(v)).isCloseTo(2, within(1e-6));
        }
    }

    /** The least distance between two drones {@code relPosition} apart closing at {@code relVelocity}, within t. */
    private static double closestApproach(Vec relPosition, Vec relVelocity, double t) {
        double s = relVelocity.dot(relVelocity) < 1e-12 ? 0
                : Math.max(0, Math.min(t, relPosition.dot(relVelocity) / relVelocity.dot(relVelocity)));
        return relPosition.minus(relVelocity.times(s)).length();
    }
}
