package org.collisionsim.vehicle.emulator;

/**
 * How LOITER/POSHOLD and BRAKE bring the copter to a stop, fitted to SITL 3.5.7 (docs/emulator-fidelity.md,
 * "Avoidance manoeuvres"): a hold point starts where the copter is and, if it coasts, moves on at
 * min(speed, {@code coastSpeedMps}) slowing by drag; the copter follows it with a position and a velocity gain, its
 * acceleration limited in size and in jerk.
 *
 * @param coastSpeedMps   top speed the hold point coasts on at (0: it stays where the stop began)
 * @param dragPerS        rate at which the coasting hold point slows (fraction of its speed per second)
 * @param minDecelMps2    the coasting hold point slows by at least this
 * @param posGainPerS     how hard the copter is pulled back to the hold point
 * @param velGainPerS     how hard the copter's velocity is matched to the hold point's
 * @param maxAccelMps2    largest commanded acceleration
 * @param jerkMps3        how fast the commanded acceleration may change
 */
record StopController(double coastSpeedMps, double dragPerS, double minDecelMps2, double posGainPerS,
                      double velGainPerS, double maxAccelMps2, double jerkMps3) {

    /** LOITER/POSHOLD: from 10 m/s SITL stops in about 15 m, overshooting and coming back 2.5 m. */
    static final StopController LOITER = new StopController(5.0, 0.5, 0.25, 0.3, 1.2, 5.0, 20.0);
    /** BRAKE: a velocity controller alone, harder than LOITER (SITL: 11 m from 10 m/s). */
    static final StopController BRAKE = new StopController(0, 0, 0, 0, 2.0, 9.0, 10.0);

    boolean coasts() {
        return coastSpeedMps > 0;
    }
}
