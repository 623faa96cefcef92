package org.collisionsim.experiment;

import java.util.List;
import org.collisionsim.clock.EventLoop;
import org.collisionsim.report.CollisionRecord;
import org.collisionsim.report.Separations;

/**
 * The whole run at one simulated instant, emitted at the listener's snapshot period.
 *
 * @param simS           simulation clock, seconds
 * @param testTimeS      seconds since the test started, or NaN before it
 * @param drones         by id, ascending
 * @param collisions     every collision so far
 * @param separations    how close drones came during the test so far, 3D and each way (NaN when none yet)
 * @param pacing         a paced run's pace so far (the speed-up asked and achieved); null on virtual time or replay
 */
public record FleetSnapshot(double simS, double testTimeS, Phase phase, List<DroneSnapshot> drones,
                            List<CollisionRecord> collisions, Separations separations, EventLoop.Pacing pacing) {

    public FleetSnapshot {
        drones = List.copyOf(drones);
        collisions = List.copyOf(collisions);
    }
}
