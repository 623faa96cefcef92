package org.collisionsim.protocol.orca;

import org.collisionsim.api.OwnState;

/**
 * A drone's own horizontal velocity from its successive positions (the heading a flight controller reports is
 * where its nose points, not where it flies), falling back to ground speed along the heading until two positions
 * at least {@link #MIN_GAP_NANOS} apart were seen.
 */
final class OwnVelocity {

    static final long MIN_GAP_NANOS = 100_000_000L;

    private long sampleNanos = Long.MIN_VALUE;
    private double sampleEast;
    private double sampleNorth;
    private Orca.Vec velocity;

    /** Takes {@code s} into account and answers the velocity now, x east and y north (m/s). */
    Orca.Vec update(OwnState s) {
        if (s.utm() == null) {
            return Orca.Vec.ZERO;
        }
        if (sampleNanos == Long.MIN_VALUE) {
            take(s);
        } else if (s.positionNanos() - sampleNanos >= MIN_GAP_NANOS) {
            double dt = (s.positionNanos() - sampleNanos) / 1e9;
            velocity = new Orca.Vec((s.utm().eastingM() - sampleEast) / dt, (s.utm().northingM() - sampleNorth) / dt);
            take(s);
        }
        if (velocity != null) {
            return velocity;
        }
        double h = Math.toRadians(s.headingDeg());
        return new Orca.Vec(s.groundSpeedMps() * Math.sin(h), s.groundSpeedMps() * Math.cos(h));
    }

    private void take(OwnState s) {
        sampleNanos = s.positionNanos();
        sampleEast = s.utm().eastingM();
        sampleNorth = s.utm().northingM();
    }
}
