package org.collisionsim.experiment;

import java.math.BigDecimal;
import java.util.Locale;
import java.util.Optional;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.geo.Geodesy;
import org.collisionsim.mission.Scenario;

/**
 * Two drones that start (on the ground, at their first waypoint) closer than the collision radius are inside each
 * other's collision volume the moment the test starts: no protocol can act, and the run would report a collision
 * that says nothing of the protocol. This finds the closest such pair.
 */
public final class CloseStarts {

    private CloseStarts() {
    }

    /** The one line saying which drones start within {@code medium}'s collision radius, if any do. */
    public static Optional<String> problem(Scenario scenario, MediumConfig medium) {
        double radiusM = medium.collisionDistanceM();
        int a = 0;
        int b = 0;
        double closestM = Double.POSITIVE_INFINITY;
        for (int i = 1; i <= scenario.droneCount(); i++) {
            for (int j = i + 1; j <= scenario.droneCount(); j++) {
                double d = Geodesy.horizontalDistanceM(scenario.mission(i).start(), scenario.mission(j).start());
                if (d < closestM) {
                    closestM = d;
                    a = i;
                    b = j;
                }
            }
        }
        if (closestM >= radiusM) {
            return Optional.empty();
        }
        return Optional.of(String.format(Locale.ROOT, "drones %d and %d start %.1f m apart, within the collision "
                + "distance (collision.distanceM = %s m): they collide before anything can act", a, b, closestM,
                BigDecimal.valueOf(radiusM).stripTrailingZeros().toPlainString()));
    }
}
