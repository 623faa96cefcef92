package org.collisionsim.experiment;

import java.util.List;
import java.util.Map;
import org.collisionsim.geo.UtmPoint;
import org.collisionsim.report.CollisionRecord;

/** Checks the drones' actual positions for collisions, every collision-check period, and keeps the minimum separation. */
public interface CollisionMonitor {

    /**
     * @param positions  every flying drone's current position (altitude relative to home)
     * @param testTimeS  simulated seconds since the test started
     * @return the collisions this check found (a pair is reported once)
     */
    List<CollisionRecord> check(Map<Integer, UtmPoint> positions, double testTimeS);

    /** Smallest 3D distance seen between two drones, NaN before any pair was seen. */
    double minSeparationM();
}
