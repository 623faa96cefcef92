package org.collisionsim.report;

import java.util.Locale;

/**
 * Two drones inside each other's collision cylinder: when (simulated seconds since the test started) and how far
 * apart they were then.
 *
 * @param distanceM   the 3D distance, √(horizontal² + vertical²)
 * @param horizontalM the horizontal separation; NaN when read from results written before it was recorded
 * @param verticalM   the vertical separation; NaN likewise
 */
public record CollisionRecord(int droneA, int droneB, double timeS, double distanceM, double horizontalM,
                              double verticalM) {

    public static CollisionRecord of(int droneA, int droneB, double timeS, double horizontalM, double verticalM) {
        return new CollisionRecord(droneA, droneB, timeS, Math.hypot(horizontalM, verticalM), horizontalM, verticalM);
    }

    /** The same collision at another time: on a vehicle's own clock. */
    public CollisionRecord atTimeS(double seconds) {
        return new CollisionRecord(droneA, droneB, seconds, distanceM, horizontalM, verticalM);
    }

    /** "4.7 m apart horizontally, 0.3 m vertically"; "4.0 m apart" (3D) for older results without the two. */
    public String separation() {
        return Double.isNaN(horizontalM) || Double.isNaN(verticalM)
                ? String.format(Locale.ROOT, "%.1f m apart", distanceM)
                : String.format(Locale.ROOT, "%.1f m apart horizontally, %.1f m vertically", horizontalM, verticalM);
    }

    /** The line of the run's log and of summary.txt. */
    public String describe() {
        return String.format(Locale.ROOT, "COLLISION between drones %d and %d at %s: %s", droneA, droneB,
                SummaryText.minSec(timeS), separation());
    }
}
