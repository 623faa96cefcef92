package org.collisionsim.vehicle.emulator;

/**
 * ArduCopter 3.5's straight-line waypoint navigation (AC_WPNav): a target point runs along the track from the origin
 * to the destination and the copter chases it. The target speeds up at twice WPNAV_ACCEL up to WPNAV_SPEED but may
 * be at most a leash from the copter (so less far along the track when the copter is off it), the leash being the
 * distance AC_PosControl's square-root controller needs to stop from WPNAV_SPEED at WPNAV_ACCEL; while the copter
 * still flies away from the track faster than WPNAV_ACCEL / POS_XY_P (after a turn sharper than about 96°), the
 * target waits at the track's start, so the copter flies through such a corner. A normal waypoint makes the
 * target slow down on its last v²/4a to stop there (at √(4·a·d)), and counts as reached once the target is there
 * and the copter within WPNAV_RADIUS; a "fast" one (3.5 makes every NAV_WAYPOINT without a hold time fast) counts as
 * reached as soon as the target is there, the copter still a leash behind at full speed: that is why SITL lands some
 * 50 m short of a mission's last waypoint when LAND follows, and why it cuts corners.
 *
 * <p>Facts from ArduPilot's Copter-3.5 AC_WPNav / AC_PosControl (its POS_XY_P of 1/s); the code is our own.
 */
final class WaypointTrack {

    /** AC_PosControl's POS_XY_P: the position gain of the square-root controller, 1/s. */
    static final double POS_GAIN_PER_S = 1.0;
    /** 3.5's slowest target speed while slowing down for a normal waypoint. */
    private static final double SLOWEST_TARGET_MPS = 0.5;

    private double originEast;
    private double originNorth;
    private double destEast;
    private double destNorth;
    private double unitEast;
    private double unitNorth;
    private double lengthM;
    private boolean fast;
    /** How far along the track the target point is. */
    private double desiredM;
    private double targetSpeedMps;
    private boolean slowingDown;

    /**
     * A new track; the target starts at the origin, at the copter's speed along the track.
     *
     * @param fast whether the destination counts as reached when the target gets there (no stop)
     */
    void start(double fromEast, double fromNorth, double toEast, double toNorth, boolean fast, double velEastMps,
               double velNorthMps, double maxSpeedMps) {
        originEast = fromEast;
        originNorth = fromNorth;
        destEast = toEast;
        destNorth = toNorth;
        lengthM = Math.hypot(toEast - fromEast, toNorth - fromNorth);
        unitEast = lengthM > 0 ? (toEast - fromEast) / lengthM : 0;
        unitNorth = lengthM > 0 ? (toNorth - fromNorth) / lengthM : 0;
        this.fast = fast;
        desiredM = 0;
        slowingDown = false;
        targetSpeedMps = Math.max(0, Math.min(maxSpeedMps, velEastMps * unitEast + velNorthMps * unitNorth));
    }

    /** The destination is no longer passed at speed: the target slows down to stop there (a hold time follows). */
    void stopAtDestination() {
        fast = false;
    }

    /** Moves the target point on by one step, given where the copter is and how fast it moves. */
    void advance(double east, double north, double velEastMps, double velNorthMps, double dt, double speedMps,
                 double accelMps2) {
        double relEast = east - originEast;
        double relNorth = north - originNorth;
        double covered = relEast * unitEast + relNorth * unitNorth;
        double offTrack = Math.hypot(relEast - covered * unitEast, relNorth - covered * unitNorth);
        double leash = leashM(speedMps, accelMps2);
        // the target may be a leash from the copter: along the track, that leaves √(leash² − off-track²)
        double slack = leash > offTrack ? Math.sqrt(leash * leash - offTrack * offTrack) : 0;
        double desiredMax = covered + slack;
        boolean atLeash = desiredM >= desiredMax;
        double alongMps = velEastMps * unitEast + velNorthMps * unitNorth;
        double linearMps = accelMps2 / POS_GAIN_PER_S;
        if (alongMps < -linearMps) {
            // still flying away from this track (a turn sharper than about 96°): the target waits at the corner
            targetSpeedMps = 0;
        } else {
            if (!atLeash) {
                targetSpeedMps += 2 * accelMps2 * dt;
            }
            targetSpeedMps = Math.max(0, Math.min(speedMps, targetSpeedMps));
            if (Math.abs(alongMps) < linearMps) {
                // nearly stopped along the track: the target keeps within WPNAV_ACCEL / POS_XY_P of the copter's speed
                targetSpeedMps = Math.max(alongMps - linearMps, Math.min(alongMps + linearMps, targetSpeedMps));
            }
        }
        if (!fast) {
            double left = lengthM - desiredM;
            slowingDown |= left <= speedMps * speedMps / (4 * accelMps2);
            if (slowingDown) {
                targetSpeedMps = Math.min(targetSpeedMps, Math.max(SLOWEST_TARGET_MPS, Math.sqrt(4 * accelMps2
                        * Math.max(0, left))));
            }
        }
        if (!atLeash) {
            desiredM += targetSpeedMps * dt;
            if (desiredM > desiredMax) {
                desiredM = desiredMax;
                targetSpeedMps = Math.max(0, targetSpeedMps - 2 * accelMps2 * dt);
            }
        }
        desiredM = Math.max(0, Math.min(lengthM, desiredM));
    }

    double targetEastM() {
        return originEast + unitEast * desiredM;
    }

    double targetNorthM() {
        return originNorth + unitNorth * desiredM;
    }

    double destinationEastM() {
        return destEast;
    }

    double destinationNorthM() {
        return destNorth;
    }

    /** Whether the destination is reached: the target is there and, unless fast, the copter within the radius. */
    boolean reached(double east, double north, double radiusM) {
        return desiredM >= lengthM && (fast || Math.hypot(destEast - east, destNorth - north) <= radiusM);
    }

    /**
     * AC_PosControl's leash: how far the square-root controller's target may be from the copter, the distance it
     * needs to come to a stop from {@code speedMps} at {@code accelMps2}.
     */
    static double leashM(double speedMps, double accelMps2) {
        double k = POS_GAIN_PER_S;
        if (speedMps <= accelMps2 / k) {
            return Math.max(1.0, speedMps / k);
        }
        return Math.max(1.0, accelMps2 / (2 * k * k) + speedMps * speedMps / (2 * accelMps2));
    }

    /**
     * AC_PosControl's square-root controller: the speed toward a target {@code errorM} away, linear close in and
     * growing with the square root of the distance beyond, so that decelerating at {@code accelMps2} stops there.
     */
    static double sqrtControllerMps(double errorM, double accelMps2) {
        double k = POS_GAIN_PER_S;
        double linear = accelMps2 / (2 * k * k);
        return errorM > 2 * linear ? Math.sqrt(2 * accelMps2 * (errorM - linear)) : k * errorM;
    }
}
