package org.collisionsim.protocol.thesis;

import java.util.List;
import java.util.function.DoubleSupplier;
import org.collisionsim.protocol.thesis.Beacon.BeaconPoint;
import org.collisionsim.api.UtmPoint;

/**
 * Collision risk between two beacons (SPEC §8, thesis §8.5.1). Point k of a beacon is where its sender will be
 * at {@code fixNanos + k·hop}. Own point i and other point j are a risk iff they are closer than the risk
 * distance horizontally, closer than the risk altitude difference vertically, less than the risk time apart,
 * and own point i is within the maximum distance of my current position (a risk far ahead is not acted on).
 * <p>
 * A stationary beacon (a single point, or a sender standing still / saying go on please, whose further points
 * are waypoints, not timed predictions) is reduced to its first point and has no time: the sender stays
 * there, so any time of the other drone matches it.
 * <p>
 * A drone <em>holding still in the protocol</em> (stand still or go on please, slower than 0.5 m/s) is a risk only
 * within the safe distance of my path (the segments between my points), not the risk distance: it has promised to
 * look before it moves again (docs/protocol.md, "More than two drones"), and passing at the safe distance is what
 * the protocol does with a drone saying go on please. Held at the risk distance, hovering drones 8 to 20 m off each
 * other's routes blocked each other in rings until the deadlock timeout.
 */
public final class RiskCheck {

    private final double riskDistanceSq;
    private final double riskAltitudeM;
    private final long riskTimeNanos;
    private final DoubleSupplier maxDistanceM;
    private final long hopNanos;
    private final double safeDistanceSq;

    public RiskCheck(ProtocolConfig config) {
        this(config, config::maxDistanceToRiskM);
    }

    /** With the farthest risk point that makes me act read at every check (MBCAP: it grows with my speed). */
    public RiskCheck(ProtocolConfig config, DoubleSupplier maxDistanceM) {
        this.riskDistanceSq = config.riskDistanceM() * config.riskDistanceM();
        this.riskAltitudeM = config.riskAltitudeM();
        this.riskTimeNanos = config.riskTime().toNanos();
        this.maxDistanceM = maxDistanceM;
        this.hopNanos = config.hop().toNanos();
        this.safeDistanceSq = config.safeDistanceM() * config.safeDistanceM();
        if (hopNanos <= 0) {
            throw new IllegalArgumentException("hop must be positive, got " + config.hop());
        }
    }

    /** True when the sender holds its position: its points after the first are not timed predictions. */
    public static boolean isStationary(Beacon b) {
        return b.points().size() == 1 || b.state() == ProtocolState.STAND_STILL
                || b.state() == ProtocolState.GO_ON_PLEASE;
    }

    /** True when the sender holds still in the protocol (stand still or go on please, and stopped). */
    public static boolean isHolding(Beacon b) {
        return (b.state() == ProtocolState.STAND_STILL || b.state() == ProtocolState.GO_ON_PLEASE)
                && b.speedMps() < CollisionDetector.ARRIVAL_SPEED_MPS;
    }

    /** Whether my beacon and the other's collide somewhere close enough to me to act now. */
    public boolean hasRisk(TimedBeacon own, TimedBeacon other, UtmPoint myPosition) {
        List<BeaconPoint> mine = own.beacon().points();
        List<BeaconPoint> theirs = other.beacon().points();
        if (mine.isEmpty() || theirs.isEmpty()) {
            return false;
        }
        if (isHolding(other.beacon())) {
            return passesNear(mine, isStationary(own.beacon()) ? 1 : mine.size(), theirs.get(0), myPosition);
        }
        boolean ownStill = isStationary(own.beacon());
        boolean otherStill = isStationary(other.beacon());
        boolean timeless = ownStill || otherStill;
        int ownCount = ownStill ? 1 : mine.size();
        int otherCount = otherStill ? 1 : theirs.size();
        long ownFix = own.fixNanos();
        long otherFix = other.fixNanos();
        double maxDistanceSq = sq(maxDistanceM.getAsDouble());
        double meX = myPosition.eastingM();
        double meY = myPosition.northingM();
        for (int i = 0; i < ownCount; i++) {
            BeaconPoint p = mine.get(i);
            double px = p.x();
            double py = p.y();
            if (sq(px - meX) + sq(py - meY) >= maxDistanceSq) {
                continue;
            }
            int from = 0;
            int to = otherCount - 1;
            long ti = ownFix + i * hopNanos;
            if (!timeless) {
                // Times of the other's points rise by one hop per point: only a window of j can match ti.
                from = (int) Math.min(otherCount, Math.max(0, Math.floorDiv(ti - riskTimeNanos - otherFix, hopNanos)));
                to = (int) Math.max(-1, Math.min(to, Math.floorDiv(ti + riskTimeNanos - otherFix, hopNanos) + 1));
            }
            for (int j = from; j <= to; j++) {
                if (!timeless && Math.abs(ti - (otherFix + j * hopNanos)) >= riskTimeNanos) {
                    continue;
                }
                BeaconPoint q = theirs.get(j);
                if (Math.abs(p.z() - q.z()) < riskAltitudeM && sq(px - q.x()) + sq(py - q.y()) < riskDistanceSq) {
                    return true;
                }
            }
        }
        return false;
    }

    /**
     * Whether my path (the segments between my first {@code count} points, those within the maximum distance of me)
     * passes nearer than the safe distance to a drone holding still at {@code q}.
     */
    private boolean passesNear(List<BeaconPoint> mine, int count, BeaconPoint q, UtmPoint me) {
        double maxDistanceSq = sq(maxDistanceM.getAsDouble());
        for (int i = 0; i < count; i++) {
            BeaconPoint a = mine.get(i);
            if (sq(a.x() - me.eastingM()) + sq(a.y() - me.northingM()) >= maxDistanceSq) {
                continue;
            }
            BeaconPoint b = i + 1 < count ? mine.get(i + 1) : a;
            if (Math.abs(a.z() - q.z()) < riskAltitudeM
                    && distanceSqToSegment(q.x(), q.y(), a.x(), a.y(), b.x(), b.y()) < safeDistanceSq) {
                return true;
            }
        }
        return false;
    }

    /**
     * Whether the straight move from {@code from} to {@code to} (moving aside) comes near the other drone: within
     * the safe distance of where it holds still, or within the risk distance of any of its predicted points,
     * whatever their time (the move takes a few seconds, its timing is not known).
     */
    public boolean blocksMove(UtmPoint from, UtmPoint to, TimedBeacon other) {
        List<BeaconPoint> theirs = other.beacon().points();
        boolean holding = isHolding(other.beacon());
        int count = holding || isStationary(other.beacon()) ? Math.min(1, theirs.size()) : theirs.size();
        double limitSq = holding ? safeDistanceSq : riskDistanceSq;
        for (int j = 0; j < count; j++) {
            BeaconPoint q = theirs.get(j);
            if (Math.abs(from.altM() - q.z()) < riskAltitudeM && distanceSqToSegment(q.x(), q.y(),
                    from.eastingM(), from.northingM(), to.eastingM(), to.northingM()) < limitSq) {
                return true;
            }
        }
        return false;
    }

    private static double distanceSqToSegment(double px, double py, double ax, double ay, double bx, double by) {
        double dx = bx - ax;
        double dy = by - ay;
        double len2 = dx * dx + dy * dy;
        double s = len2 == 0 ? 0 : Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len2));
        return sq(px - (ax + s * dx)) + sq(py - (ay + s * dy));
    }

    private static double sq(double v) {
        return v * v;
    }
}
