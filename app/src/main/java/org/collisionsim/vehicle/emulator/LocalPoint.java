package org.collisionsim.vehicle.emulator;

/** A point of the {@link LocalFrame}: metres east, north and up of home. */
record LocalPoint(double eastM, double northM, double upM) {
}
