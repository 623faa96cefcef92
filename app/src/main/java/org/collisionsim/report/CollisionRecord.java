package org.collisionsim.report;

/** Two drones closer than the collision thresholds: when (simulated seconds since the test started) and how close. */
public record CollisionRecord(int droneA, int droneB, double timeS, double distanceM) {
}
