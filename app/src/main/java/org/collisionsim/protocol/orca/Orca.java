package org.collisionsim.protocol.orca;

import java.util.ArrayList;
import java.util.List;

/**
 * The geometry of optimal reciprocal collision avoidance in the plane (J. van den Berg, S. J. Guy, M. Lin and
 * D. Manocha, "Reciprocal n-Body Collision Avoidance", ISRR 2009): the ORCA half-plane a neighbour puts on a
 * drone's velocity, and the linear program that picks the velocity closest to the preferred one inside every
 * half-plane and a speed disc, with the paper's fallback (the velocity that violates the half-planes the least)
 * when they leave nothing. Pure functions of their arguments: no clock, no state. Written from the paper.
 */
final class Orca {

    private static final double EPS = 1e-9;

    private Orca() {
    }

    /** A velocity or position in the plane: x east, y north (m/s or m). */
    record Vec(double x, double y) {
        static final Vec ZERO = new Vec(0, 0);

        Vec plus(Vec o) {
            return new Vec(x + o.x, y + o.y);
        }

        Vec minus(Vec o) {
            return new Vec(x - o.x, y - o.y);
        }

        Vec times(double k) {
            return new Vec(x * k, y * k);
        }

        double dot(Vec o) {
            return x * o.x + y * o.y;
        }

        /** The z of the cross product: positive when {@code o} is counter-clockwise of this. */
        double cross(Vec o) {
            return x * o.y - y * o.x;
        }

        double length() {
            return Math.hypot(x, y);
        }

        Vec unit() {
            double l = length();
            return l < EPS ? ZERO : new Vec(x / l, y / l);
        }
    }

    /**
     * A half-plane of allowed velocities: the points on the line through {@code point} along the unit vector
     * {@code direction} and left of it (counter-clockwise).
     */
    record HalfPlane(Vec point, Vec direction) {
        /** How far {@code v} lies outside (positive) or inside (negative or zero). */
        double violation(Vec v) {
            return direction.cross(point.minus(v));
        }

        boolean allows(Vec v) {
            return violation(v) <= EPS;
        }
    }

    /**
     * The ORCA half-plane of drone A's velocities against neighbour B: A takes {@code share} of the change of
     * relative velocity that takes it to the edge of the velocity obstacle (½ for reciprocity).
     *
     * @param relPosition B's position minus A's (m)
     * @param velocityA   A's velocity now
     * @param velocityB   B's velocity now
     * @param radius      the combined radius: the centres closer than this are a conflict (m)
     * @param horizonS    the time horizon τ: conflicts later than this are ignored (s)
     * @param stepS       the time step used instead of τ when they already overlap (s)
     */
    static HalfPlane halfPlane(Vec relPosition, Vec velocityA, Vec velocityB, double radius, double horizonS,
                               double stepS, double share) {
        Vec p = relPosition;
        Vec v = velocityA.minus(velocityB);
        double dist2 = p.dot(p);
        double r2 = radius * radius;
        Vec u;
        Vec direction;
        if (dist2 > r2) {
            // the truncated cone: apex at the origin, legs tangent to the disc of radius r/τ around p/τ
            Vec w = v.minus(p.times(1 / horizonS));
            double wp = w.dot(p);
            if (wp < 0 && wp * wp > r2 * w.dot(w)) {
                // nearest the disc that truncates the cone
                Vec n = w.unit();
                u = n.times(radius / horizonS - w.length());
                direction = new Vec(n.y(), -n.x());
            } else {
                double leg = Math.sqrt(dist2 - r2);
                if (p.cross(w) > 0) {
                    // the left leg (counter-clockwise of p): allowed left of its direction
                    direction = new Vec(p.x() * leg - p.y() * radius, p.x() * radius + p.y() * leg)
                            .times(1 / dist2);
                } else {
                    // the right leg: its reversed direction has the outside on its left
                    direction = new Vec(p.x() * leg + p.y() * radius, -p.x() * radius + p.y() * leg)
                            .times(-1 / dist2);
                }
                u = direction.times(v.dot(direction)).minus(v);
            }
        } else {
            // already closer than the radius: get out within one step
            Vec w = v.minus(p.times(1 / stepS));
            Vec n = w.length() < EPS ? p.unit().times(-1) : w.unit();
            if (n.length() < EPS) {
                n = new Vec(1, 0);
            }
            u = n.times(radius / stepS - w.length());
            direction = new Vec(n.y(), -n.x());
        }
        return new HalfPlane(velocityA.plus(u.times(share)), direction);
    }

    /**
     * The velocity within {@code maxSpeed} closest to {@code preferred} that every half-plane allows, or, when
     * none does, the one within {@code maxSpeed} whose largest violation is least (the paper's 3-D program).
     */
    static Vec solve(List<HalfPlane> planes, double maxSpeed, Vec preferred) {
        Vec[] result = {preferred};
        int failed = program2(planes, maxSpeed, preferred, false, result);
        if (failed < planes.size()) {
            program3(planes, failed, maxSpeed, result);
        }
        return result[0];
    }

    /** Whether every half-plane allows {@code v}. */
    static boolean feasible(List<HalfPlane> planes, Vec v) {
        for (HalfPlane h : planes) {
            if (!h.allows(v)) {
                return false;
            }
        }
        return true;
    }

    /**
     * The incremental 2-D program: each half-plane in turn, the best point moved onto its line when it violates
     * it. Leaves the answer in {@code out[0]}; returns the number of planes (all met) or the index of the first
     * that cannot be met.
     *
     * @param alongDirection {@code target} is a unit direction to go furthest along, not a point to be near
     */
    static int program2(List<HalfPlane> planes, double maxSpeed, Vec target, boolean alongDirection, Vec[] out) {
        Vec best;
        if (alongDirection) {
            best = target.times(maxSpeed);
        } else if (target.length() > maxSpeed) {
            best = target.unit().times(maxSpeed);
        } else {
            best = target;
        }
        for (int i = 0; i < planes.size(); i++) {
            if (planes.get(i).violation(best) > EPS) {
                Vec onLine = program1(planes, i, maxSpeed, target, alongDirection);
                if (onLine == null) {
                    out[0] = best;
                    return i;
                }
                best = onLine;
            }
        }
        out[0] = best;
        return planes.size();
    }

    /** The best point on line {@code i} within the disc and the half-planes before it, or null when none. */
    private static Vec program1(List<HalfPlane> planes, int i, double maxSpeed, Vec target, boolean alongDirection) {
        HalfPlane line = planes.get(i);
        Vec p = line.point();
        Vec d = line.direction();
        double b = p.dot(d);
        double disc = b * b + maxSpeed * maxSpeed - p.dot(p);
        if (disc < 0) {
            return null;
        }
        double root = Math.sqrt(disc);
        double lo = -b - root;
        double hi = -b + root;
        for (int j = 0; j < i; j++) {
            HalfPlane other = planes.get(j);
            // p + t·d is allowed by j when other.direction × (p + t·d − other.point) ≥ 0
            double c = other.direction().cross(p.minus(other.point()));
            double k = other.direction().cross(d);
            if (Math.abs(k) < EPS) {
                if (c < -EPS) {
                    return null;
                }
                continue;
            }
            double t = -c / k;
            if (k > 0) {
                lo = Math.max(lo, t);
            } else {
                hi = Math.min(hi, t);
            }
            if (lo > hi + EPS) {
                return null;
            }
        }
        double t;
        if (alongDirection) {
            t = target.dot(d) > 0 ? hi : lo;
        } else {
            t = Math.max(lo, Math.min(hi, d.dot(target.minus(p))));
        }
        return p.plus(d.times(t));
    }

    /**
     * The paper's 3-D program, for half-planes that leave no velocity: from {@code first} on, each plane violated
     * more than the answer's worst so far is taken as the one to meet best, the others projected onto it (the
     * lines where their violation equals its own), and the point furthest into it found by the 2-D program.
     */
    private static void program3(List<HalfPlane> planes, int first, double maxSpeed, Vec[] result) {
        double worst = 0;
        for (int i = first; i < planes.size(); i++) {
            HalfPlane hi = planes.get(i);
            if (hi.violation(result[0]) <= worst) {
                continue;
            }
            List<HalfPlane> projected = new ArrayList<>(i);
            for (int j = 0; j < i; j++) {
                HalfPlane hj = planes.get(j);
                double k = hi.direction().cross(hj.direction());
                Vec point;
                if (Math.abs(k) < EPS) {
                    if (hi.direction().dot(hj.direction()) > 0) {
                        continue; // parallel, same side: the stricter of the two is met with i
                    }
                    point = hi.point().plus(hj.point()).times(0.5);
                } else {
                    double t = hj.direction().cross(hi.point().minus(hj.point())) / hj.direction().cross(hi.direction());
                    point = hi.point().minus(hi.direction().times(t));
                }
                projected.add(new HalfPlane(point, hj.direction().minus(hi.direction()).unit()));
            }
            Vec[] candidate = {result[0]};
            Vec inward = new Vec(-hi.direction().y(), hi.direction().x());
            if (program2(projected, maxSpeed, inward, true, candidate) == projected.size()) {
                result[0] = candidate[0];
            }
            worst = hi.violation(result[0]);
        }
    }
}
