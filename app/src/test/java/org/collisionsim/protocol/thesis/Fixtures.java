package org.collisionsim.protocol.thesis;

import java.util.ArrayList;
import java.util.List;
import org.collisionsim.protocol.thesis.Beacon.BeaconPoint;
import org.collisionsim.api.UtmPoint;

/** Synthetic beacons in a local frame of UTM zone 30N around easting 700000, northing 4373000. */
final class Fixtures {

    static final double E0 = 700_000;
    static final double N0 = 4_373_000;
    static final double ALT_M = 20;
    static final long HOP_NANOS = ProtocolConfig.defaults().hop().toNanos();

    private Fixtures() {
    }

    /** A UTM point at the given offsets east and north of the frame's origin, at the default altitude. */
    static UtmPoint utm(double east, double north) {
        return utm(east, north, ALT_M);
    }

    static UtmPoint utm(double east, double north, double alt) {
        return new UtmPoint(E0 + east, N0 + north, alt, 30, false);
    }

    static BeaconPoint point(UtmPoint p) {
        return new BeaconPoint((float) p.eastingM(), (float) p.northingM(), (float) p.altM());
    }

    /** Points a drone flying a straight line from start at the given velocity would predict: one per hop. */
    static List<BeaconPoint> line(UtmPoint start, double vEastMps, double vNorthMps, int count) {
        List<BeaconPoint> out = new ArrayList<>(count);
        for (int k = 0; k < count; k++) {
            double t = k * HOP_NANOS / 1e9;
            out.add(new BeaconPoint((float) (start.eastingM() + vEastMps * t),
                    (float) (start.northingM() + vNorthMps * t), (float) start.altM()));
        }
        return out;
    }

    static Beacon beacon(int id, ProtocolState state, int avoiding, double speedMps, long ageNanos,
                         List<BeaconPoint> points) {
        return new Beacon((short) id, (short) 0, 0, state, (short) avoiding, (float) speedMps, ageNanos, points);
    }

    /** A drone in normal flight on a straight line, fix now. */
    static Beacon flying(int id, UtmPoint start, double vEastMps, double vNorthMps) {
        return beacon(id, ProtocolState.NORMAL, -1, Math.hypot(vEastMps, vNorthMps), 0,
                line(start, vEastMps, vNorthMps, 50));
    }

    /** A drone holding a position: its position, then (standing still) the waypoints it has not passed. */
    static Beacon holding(int id, ProtocolState state, int avoiding, UtmPoint... points) {
        List<BeaconPoint> out = new ArrayList<>();
        for (UtmPoint p : points) {
            out.add(point(p));
        }
        return beacon(id, state, avoiding, 0, 0, out);
    }

    static TimedBeacon at(Beacon b, long nanos) {
        return new TimedBeacon(b, nanos);
    }

    /** Records the orders a detector gives. */
    static final class RecordingActions implements AvoidanceActions {
        final List<String> orders = new ArrayList<>();
        final List<UtmPoint> targets = new ArrayList<>();

        @Override
        public void stop() {
            orders.add("stop");
        }

        @Override
        public void moveTo(UtmPoint safePoint) {
            orders.add("moveTo");
            targets.add(safePoint);
        }

        @Override
        public void resume() {
            orders.add("resume");
        }

        @Override
        public void land() {
            orders.add("land");
        }
    }
}
