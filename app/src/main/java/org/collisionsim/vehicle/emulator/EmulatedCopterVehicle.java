package org.collisionsim.vehicle.emulator;

import org.collisionsim.mavlink.DroneState;
import org.collisionsim.vehicle.Vehicle;

/** A vehicle that is an emulated copter, on a socket or on virtual time: it can tell what it believes itself. */
public interface EmulatedCopterVehicle extends Vehicle {

    /** The copter's own view of itself as of its last physics tick (null before {@link #start()}). */
    DroneState state();
}
