package org.collisionsim.experiment;

import java.util.concurrent.CompletableFuture;
import org.collisionsim.mavlink.Action;

/**
 * What the engine does with a drone whose protocol failed after giving it orders (a stop, a move aside, a speed): it
 * puts the drone back on its mission as {@code DroneContext.resumeMission} does — AUTO, which flies on to the
 * waypoint it was heading for, then the throttle override released — at its mission speed; a drone that refuses
 * AUTO is landed where it is. Either way the failure costs that drone its protocol, not the run its drones.
 */
final class MissionRecovery {

    private final Action action;
    private final double missionSpeedMps;

    MissionRecovery(Action action, double missionSpeedMps) {
        this.action = action;
        this.missionSpeedMps = missionSpeedMps;
    }

    /** Gives the orders; completes, on the run's loop, with what became of the drone in a few words. */
    CompletableFuture<String> start() {
        return action.resumeMission().thenCompose(resumed -> resumed.ok()
                ? action.setSpeed(missionSpeedMps).thenApply(speed -> "the engine put it back on its mission"
                        + (speed.ok() ? "" : " (its mission speed refused: " + speed + ")"))
                : action.land().thenApply(land -> "it refused AUTO (" + resumed + "), so the engine landed it"
                        + (land.ok() ? "" : " (LAND: " + land + ")")));
    }
}
