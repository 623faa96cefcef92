package org.collisionsim.report;

import org.collisionsim.clock.EventLoop;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Everything a run reports; written as summary.txt, summary.json and drone-&lt;id&gt;.csv.
 *
 * @param speedup        simulated seconds per wall second; NaN on virtual time
 * @param outcome        completed, completed-with-failure (the protocol failed on a drone), collision, aborted or
 *                       interrupted
 * @param abortReason    why it was aborted, or null
 * @param testDurationS  from the start of the test to the last landing (or to the end of the run)
 * @param minSeparationM smallest 3D distance between any two drones during the test (NaN with one drone)
 * @param minHorizontalSeparationM smallest horizontal distance between two drones closer than the collision
 *                       cylinder's half-height vertically (NaN if none were; also in older results)
 * @param minVerticalSeparationM smallest vertical distance between two drones closer than the cylinder's radius
 *                       horizontally (NaN if none were; also in older results); below the half-height, or the
 *                       horizontal one below the radius, exactly when the run had a collision
 * @param configuration  every value used, so the run can be repeated
 * @param warnings       what went wrong without ending the run (an event that threw, a slow vehicle), in order
 * @param pacing         how a paced run kept to its speed-up; null on virtual time
 * @param waits          who waited for whom, the longest chain of waits, the risk episodes ({@link Waits#NONE} in
 *                       older results)
 */
public record RunResult(String scenario, String backend, String protocol, double speedup, long seed, String outcome,
                        String abortReason, double testDurationS, List<DroneResult> drones,
                        List<CollisionRecord> collisions, double minSeparationM, double minHorizontalSeparationM,
                        double minVerticalSeparationM, BeaconStats beacons,
                        Map<String, String> configuration, List<String> warnings, EventLoop.Pacing pacing,
                        Waits waits) {

    public RunResult {
        drones = List.copyOf(drones);
        warnings = List.copyOf(warnings);
        collisions = List.copyOf(collisions);
        configuration = Collections.unmodifiableMap(new LinkedHashMap<>(configuration));
    }

    /** The drones the protocol failed on (each has its protocolFailure), by id. */
    public List<Integer> protocolFailedDrones() {
        return drones.stream().filter(d -> !d.protocolFailure().isEmpty()).map(DroneResult::id).toList();
    }

    public Separations separations() {
        return new Separations(minSeparationM, minHorizontalSeparationM, minVerticalSeparationM);
    }
}
