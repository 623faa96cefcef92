package org.collisionsim.protocol.mbcap;

import java.time.Duration;

/**
 * MBCAP v2's risk distance: how far from a drone a predicted collision point must be acted upon at its current
 * speed v, the distance flown before it reacts plus its braking distance plus a margin,
 * {@code v·t + v²/(2a) + margin}, never above the cap. At 10 m/s with the defaults (2 s, 2.5 m/s², 20 m) that is
 * 60 m, where the thesis always used 90 m; a slow drone is no longer stopped by a risk far ahead.
 *
 * @param reaction      time before a risk is acted upon
 * @param decelerationMps2 braking of a stopping drone
 * @param marginM       added to the stopping distance
 * @param capM          the distance never exceeds this
 */
public record RiskDistance(Duration reaction, double decelerationMps2, double marginM, double capM) {

    public RiskDistance {
        if (!(decelerationMps2 > 0)) {
            throw new IllegalArgumentException("deceleration must be positive, got " + decelerationMps2);
        }
    }

    public double metres(double speedMps) {
        double v = Math.max(0, speedMps);
        return Math.min(capM, v * reaction.toNanos() / 1e9 + v * v / (2 * decelerationMps2) + marginM);
    }
}
