package org.collisionsim.vehicle.emulator;

/**
 * ArduCopter 3.5's straight-line waypoint navigation (AC_WPNav), in three dimensions: a target point runs along the
 * straight line from the origin to the destination, altitude included, and the copter chases it. Along the line
 * the target's speed, acceleration and leash are the horizontal limits (WPNAV_SPEED, WPNAV_ACCEL and their leash) and
 * the vertical ones (WPNAV_SPEED_UP or WPNAV_SPEED_DN, WPNAV_ACCEL_Z and their leash), each stretched to the line's
 * direction, whichever binds first: a level leg flies at WPNAV_SPEED, a steep one at the vertical limit with the
 * horizontal speed scaled down to stay on the line. The target speeds up at twice that acceleration but may be at
 * most a leash from the copter (so less far along the line when the copter is off it, horizontally or vertically,
 * each error measured against its own leash), the leash being the distance AC_PosControl's square-root controller
 * needs to stop from the speed at the acceleration; while the copter still flies away from the line faster than
 * the acceleration / POS_XY_P (after a turn sharper than about 96°), the target waits at the line's start, so the
 * copter flies through such a corner. A normal waypoint makes the target slow down on its last v²/4a to stop there
 * (at √(4·a·d)), and counts as reached once the target is there and the copter within WPNAV_RADIUS; a "fast" one
 * (3.5 makes every NAV_WAYPOINT without a hold time fast) counts as reached as soon as the target is there, the
 * copter still a leash behind at full speed: that is why SITL lands some 50 m short of a mission's last waypoint
 * when LAND follows, and why it cuts corners.
 *
 * <p>Facts from ArduPilot's Copter-3.5 AC_WPNav / AC_PosControl (POS_XY_P and POS_Z_P of 1/s); the code is our own.
 */
final class WaypointTrack {

    /** AC_PosControl's POS_XY_P (and POS_Z_P, the same 1/s): the position gain of the square-root controller. */
    static final double POS_GAIN_PER_S = 1.0;
    /** 3.5's slowest target speed while slowing down for a normal waypoint. */
    private static final double SLOWEST_TARGET_MPS = 0.5;

    /**
     * The AC_WPNav limits a track is flown with (read at every step: DO_CHANGE_SPEED may change them on the way).
     *
     * @param speedMps     WPNAV_SPEED, horizontal
     * @param accelMps2    WPNAV_ACCEL, horizontal
     * @param speedUpMps   WPNAV_SPEED_UP
     * @param speedDownMps WPNAV_SPEED_DN
     * @param accelZMps2   WPNAV_ACCEL_Z
     */
    record Limits(double speedMps, double accelMps2, double speedUpMps, double speedDownMps, double accelZMps2) {

        double leashXyM() {
            return leashM(speedMps, accelMps2);
        }

        double leashZM(boolean up) {
            return leashM(up ? speedUpMps : speedDownMps, accelZMps2);
        }
    }

    private LocalPoint origin;
    private LocalPoint destination;
    private double unitEast;
    private double unitNorth;
    private double unitUp;
    private double lengthM;
    private boolean fast;
    /** How far along the line the target point is. */
    private double desiredM;
    private double targetSpeedMps;
    private boolean slowingDown;

    /**
     * A new track; the target starts at the origin, at the copter's speed along the line (at most WPNAV_SPEED).
     *
     * @param fast whether the destination counts as reached when the target gets there (no stop)
     */
    void start(LocalPoint from, LocalPoint to, boolean fast, double velEastMps, double velNorthMps, double velUpMps,
               double maxSpeedMps) {
        origin = from;
        destination = to;
        double de = to.eastM() - from.eastM();
        double dn = to.northM() - from.northM();
        double du = to.upM() - from.upM();
        lengthM = Math.sqrt(de * de + dn * dn + du * du);
        unitEast = lengthM > 0 ? de / lengthM : 0;
        unitNorth = lengthM > 0 ? dn / lengthM : 0;
        unitUp = lengthM > 0 ? du / lengthM : 0;
        this.fast = fast;
        desiredM = 0;
        slowingDown = false;
        targetSpeedMps = Math.max(0, Math.min(maxSpeedMps, along(velEastMps, velNorthMps, velUpMps)));
    }

    /** The destination is no longer passed at speed: the target slows down to stop there (a hold time follows). */
    void stopAtDestination() {
        fast = false;
    }

    /** Moves the target point on by one step, given where the copter is and how fast it moves. */
    void advance(LocalPoint copter, double velEastMps, double velNorthMps, double velUpMps, double dt, Limits limits) {
        if (lengthM == 0) {
            return;
        }
        boolean climbs = unitUp >= 0;
        double speedMps = alongTrack(limits.speedMps(), climbs ? limits.speedUpMps() : limits.speedDownMps());
        double accelMps2 = alongTrack(limits.accelMps2(), limits.accelZMps2());
        double leashXy = limits.leashXyM();
        double leash = alongTrack(leashXy, limits.leashZM(climbs));
        double relEast = copter.eastM() - origin.eastM();
        double relNorth = copter.northM() - origin.northM();
        double relUp = copter.upM() - origin.upM();
        double covered = along(relEast, relNorth, relUp);
        double offUp = relUp - covered * unitUp;
        double offHorizontal = Math.hypot(relEast - covered * unitEast, relNorth - covered * unitNorth);
        // each way off the line takes its share of the leash: above it the climb leash, below it the descent one
        double off = Math.max(leash * Math.abs(offUp) / limits.leashZM(offUp >= 0), leash * offHorizontal / leashXy);
        // the target may be a leash from the copter: along the line, that leaves √(leash² − off²)
        double slack = leash > off ? Math.sqrt(leash * leash - off * off) : 0;
        double desiredMax = covered + slack;
        boolean atLeash = desiredM >= desiredMax;
        double alongMps = along(velEastMps, velNorthMps, velUpMps);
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
                // nearly stopped along the line: the target keeps within accel / POS_XY_P of the copter's speed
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
        return origin.eastM() + unitEast * desiredM;
    }

    double targetNorthM() {
        return origin.northM() + unitNorth * desiredM;
    }

    double targetUpM() {
        return origin.upM() + unitUp * desiredM;
    }

    LocalPoint destination() {
        return destination;
    }

    /**
     * Whether the destination is reached: the target is there and, unless fast, the copter within the radius of it
     * (in three dimensions, as 3.5 measures it).
     */
    boolean reached(LocalPoint copter, double radiusM) {
        if (desiredM < lengthM) {
            return false;
        }
        double de = destination.eastM() - copter.eastM();
        double dn = destination.northM() - copter.northM();
        double du = destination.upM() - copter.upM();
        return fast || Math.sqrt(de * de + dn * dn + du * du) <= radiusM;
    }

    /** The component of a vector along the line. */
    private double along(double east, double north, double up) {
        return east * unitEast + north * unitNorth + up * unitUp;
    }

    /**
     * A horizontal and a vertical limit stretched to the line's direction, the tighter one (3.5's track speed,
     * acceleration and leash); a level line takes the horizontal one as it is, a vertical line the vertical one
     * (the other, divided by zero, is infinite).
     */
    private double alongTrack(double horizontal, double vertical) {
        return Math.min(horizontal / Math.hypot(unitEast, unitNorth), vertical / Math.abs(unitUp));
    }

    /**
     * AC_PosControl's leash: how far the square-root controller's target may be from the copter, the distance it
     * needs to come to a stop from {@code speedMps} at {@code accelMps2}.
     */
    static double leashM(double speedMps, double accelMps2) {
        return Math.max(1.0, stoppingDistanceM(speedMps, accelMps2));
    }

    /**
     * How far AC_PosControl's square-root controller takes to stop from {@code speedMps} at {@code accelMps2}
     * (linear below accel / POS_XY_P, as the controller is): its stopping point is that far ahead.
     */
    static double stoppingDistanceM(double speedMps, double accelMps2) {
        double k = POS_GAIN_PER_S;
        if (speedMps <= accelMps2 / k) {
            return speedMps / k;
        }
        return accelMps2 / (2 * k * k) + speedMps * speedMps / (2 * accelMps2);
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
