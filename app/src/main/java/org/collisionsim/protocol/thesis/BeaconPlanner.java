package org.collisionsim.protocol.thesis;

import org.collisionsim.api.UtmPoint;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/**
 * Builds one drone's successive beacons (SPEC §8). The points are recomputed only every
 * {@code beaconsPerRenewal} beacons, to spare a small on-board computer; in between only Δt (time since the fix
 * the points came from) is refreshed. A change of state or avoided drone renews the points at once: points are
 * read by the mode they come with (a stand-still beacon's are waypoints, a normal one's timed predictions), so
 * the two must never disagree. Pure and single-threaded: one per drone, called by its Beaconing task.
 */
public final class BeaconPlanner {

    private final short droneId;
    private final ProtocolConfig config;
    private final BeaconSource source;

    private int sequence;
    private int sinceRenewal;
    private long pointsFixNanos;
    private float speedMps;
    private short eventCount;
    private BeaconSource.Status planned;
    private List<Beacon.BeaconPoint> points = List.of();

    public BeaconPlanner(int droneId, ProtocolConfig config, BeaconSource source) {
        this.droneId = (short) droneId;
        this.config = config;
        this.source = source;
    }

    /** The beacon to send at {@code nowNanos}. */
    public Beacon next(long nowNanos) {
        BeaconSource.Status status = source.status();
        if (sinceRenewal == 0 || !status.equals(planned)) {
            sinceRenewal = 0;
            planned = status;
            OwnFix fix = source.fix();
            // Immutable once, so the beacons in between share it without copying.
            points = List.copyOf(points(fix, status.state(), source.remainingWaypoints(), source.safePoint()));
            pointsFixNanos = fix.fixNanos();
            speedMps = (float) fix.speedMps();
            eventCount = (short) source.eventCount();
        }
        sinceRenewal = (sinceRenewal + 1) % config.beaconsPerRenewal();
        return new Beacon(droneId, eventCount, sequence++, status.state(), (short) status.avoidingId(), speedMps,
                nowNanos - pointsFixNanos, points);
    }

    /**
     * The beacon this drone would send flying its mission again from {@code fix} (at the speed it would resume at)
     * along {@code remaining}, sent at {@code nowNanos}: the path its detector checks before resuming.
     */
    public TimedBeacon resuming(OwnFix fix, List<UtmPoint> remaining, long nowNanos) {
        Beacon b = new Beacon(droneId, (short) source.eventCount(), 0, ProtocolState.NORMAL, (short) -1,
                (float) fix.speedMps(), nowNanos - fix.fixNanos(),
                points(fix, ProtocolState.NORMAL, remaining, Optional.empty()));
        return new TimedBeacon(b, nowNanos);
    }

    /**
     * The points a beacon carries in a given phase: Go on please or slower than the minimum speed → the current
     * position only; Moving aside → from the current position to the safe point; Stand still → the current position
     * then the waypoints not yet passed; otherwise → predicted positions one hop apart along the remaining route
     * at the current speed over the horizon, the first segment from the current position to the next waypoint,
     * and once the route ends its last waypoint (where the drone lands) for the rest of the horizon.
     * Stand still and Moving aside come before the speed test: a drone holding still must still show its route,
     * and one starting to move aside must show where it goes.
     */
    public List<Beacon.BeaconPoint> points(OwnFix fix, ProtocolState state, List<UtmPoint> remaining,
                                           Optional<UtmPoint> safePoint) {
        UtmPoint here = fix.position();
        List<Beacon.BeaconPoint> out = new ArrayList<>();
        out.add(point(here));
        int max = config.maxPoints();
        switch (state) {
            case GO_ON_PLEASE:
                return out;
            case STAND_STILL:
                for (UtmPoint wp : remaining) {
                    if (out.size() == max) {
                        break;
                    }
                    out.add(point(wp));
                }
                return out;
            case MOVING_ASIDE:
                if (safePoint.isEmpty()) {
                    return out;
                }
                double stepM = Math.max(fix.speedMps(), config.minSpeedToPredictMps()) * hopSeconds();
                return along(here, List.of(safePoint.get()), stepM, max, out);
            default:
                if (fix.speedMps() < config.minSpeedToPredictMps()) {
                    return out;
                }
                int horizonPoints = (int) (config.beaconHorizon().toNanos() / config.hop().toNanos());
                int n = Math.max(1, Math.min(max, horizonPoints));
                along(here, remaining, fix.speedMps() * hopSeconds(), n, out);
                // The mission ends with a landing at its last waypoint: the drone is there for the rest of the
                // horizon. Without these points a drone arriving at that spot after the last timed point matched
                // no time, and the landing drone was seen only once it had stopped (issue 8, sweep-d4-s002).
                Beacon.BeaconPoint last = out.get(out.size() - 1);
                if (!remaining.isEmpty() && last.equals(point(remaining.get(remaining.size() - 1)))) {
                    while (out.size() < n) {
                        out.add(last);
                    }
                }
                return out;
        }
    }

    /**
     * Adds points every {@code stepM} metres (horizontal) along start → route[0] → route[1] ..., until
     * {@code max} points or the end of the route, which is always included if reached; altitude is interpolated.
     */
    private static List<Beacon.BeaconPoint> along(UtmPoint start, List<UtmPoint> route, double stepM, int max,
                                                  List<Beacon.BeaconPoint> out) {
        if (!(stepM > 0)) {
            return out; // not moving (a minimum speed of 0 allows that): nothing to predict
        }
        UtmPoint from = start;
        double carryM = stepM; // distance still to go before the next point
        for (UtmPoint to : route) {
            double lengthM = from.horizontalDistanceM(to);
            double atM = carryM;
            while (atM <= lengthM && out.size() < max) {
                double f = atM / lengthM; // atM > 0, so lengthM > 0 here
                out.add(new Beacon.BeaconPoint(
                        (float) (from.eastingM() + f * (to.eastingM() - from.eastingM())),
                        (float) (from.northingM() + f * (to.northingM() - from.northingM())),
                        (float) (from.altM() + f * (to.altM() - from.altM()))));
                atM += stepM;
            }
            if (out.size() == max) {
                return out;
            }
            carryM = atM - lengthM;
            from = to;
        }
        Beacon.BeaconPoint end = point(from);
        if (!route.isEmpty() && !out.get(out.size() - 1).equals(end)) {
            out.add(end);
        }
        return out;
    }

    private double hopSeconds() {
        return config.hop().toNanos() / 1e9;
    }

    private static Beacon.BeaconPoint point(UtmPoint p) {
        return new Beacon.BeaconPoint((float) p.eastingM(), (float) p.northingM(), (float) p.altM());
    }
}
