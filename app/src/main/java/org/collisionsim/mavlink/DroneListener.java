package org.collisionsim.mavlink;

/** Telemetry callbacks of one {@link Drone}. They run on the run's event loop thread: be quick, never block. */
public interface DroneListener {

    default void onState(DroneState state) {
    }

    default void onWaypointReached(int seq) {
    }

    default void onStatusText(int severity, String text) {
    }
}
