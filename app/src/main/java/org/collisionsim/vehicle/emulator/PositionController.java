package org.collisionsim.vehicle.emulator;

/**
 * The copter's motion (ArduCopter's AC_WPNav and AC_PosControl, with the airframe reduced to a point): where it is,
 * how fast it moves, and how it flies toward what the modes and the navigator ask of it. Horizontally it flies a
 * track to a destination ({@link WaypointTrack}: chasing a target point with the square-root controller), holds a
 * stopping point, follows a LOITER/BRAKE hold point, or lets the velocity decay; vertically it holds an altitude,
 * descends to land, or climbs at the pilot's rate. Positions are in the {@link LocalFrame}. Figures and where they
 * come from: docs/emulator-fidelity.md.
 */
final class PositionController {

    /** Position gain near a hold point (1/s): the linear part of ArduPilot's square-root controller. */
    private static final double POS_KP = WaypointTrack.POS_GAIN_PER_S;
    /** Turns toward a hold point are limited to this lateral acceleration. */
    private static final double LATERAL_ACCEL_MPS2 = 3.0;
    /**
     * How the airframe follows the velocity the square-root controller asks for on a track, fitted to SITL 3.5.7's
     * speed-ups from a hover at 10 and 5 m/s (docs/emulator-fidelity.md): it takes this fraction of a change of the
     * asked velocity at once, and closes the rest of the gap at a rate of {@link #TRACK_GAP_CLOSING_MPS2} / WPNAV_SPEED
     * per second (0.17/s at 10 m/s, 0.34/s at 5 m/s). SITL's simulated copter, with the attitude and motor dynamics the
     * emulator does not have, lags the asked velocity so; the target then runs further ahead early on and the copter
     * nears full speed sooner than one holding the asked velocity exactly (9.5 m/s some 20 s after starting, not 24 s).
     */
    private static final double TRACK_FEED_FORWARD = 0.6;
    private static final double TRACK_GAP_CLOSING_MPS2 = 1.7;
    /** The most a lean of ANGLE_MAX (45°) accelerates the copter horizontally: g·tan 45°. */
    private static final double MAX_LEAN_ACCEL_MPS2 = 9.8;
    /** SITL keeps flying on for this long after LOITER or BRAKE is commanded before it starts to stop. */
    static final long STOP_LATENCY_NANOS = 200_000_000L;
    /**
     * SITL 3.5.7 starts to descend about this long after a landing begins (mission LAND at 10 m/s: 0.5 s into the
     * stop; LAND from a 5 m hover: 12.8 s to disarmed, some 0.5 s more than the descent and the land detector).
     */
    static final long DESCENT_LATENCY_NANOS = 500_000_000L;
    /** Above this ground speed the heading follows the track. */
    private static final double HEADING_FROM_TRACK_MPS = 0.5;
    /** An altitude target above this makes an armed copter on the ground lift off. */
    private static final double LIFT_OFF_TARGET_M = 0.5;

    private enum Vertical { PILOT, ALTITUDE, DESCEND }

    private final CopterParameters params;
    private final WindGusts wind;

    private double east;
    private double north;
    private double up;
    private double velEast;
    private double velNorth;
    private double velUp;
    private double headingDeg;

    private final WaypointTrack track = new WaypointTrack();
    /** Flying {@link #track} (else holding a point, or no horizontal target). */
    private boolean tracking;
    /** The velocity the square-root controller asked for at the last step on the track (null: none yet). */
    private double[] lastAskedVelocity;
    private boolean steerToPoint;
    private Vertical vertical = Vertical.PILOT;
    private double targetEast;
    private double targetNorth;
    private double targetUp;
    private double holdDecelMps2;
    private long descentStartNanos;
    /** LOITER/POSHOLD/BRAKE: the stop under way (null: none), the point held, how it still moves, the command. */
    private StopController stop;
    private long stopStartNanos;
    private double holdEast;
    private double holdNorth;
    private double holdVelEast;
    private double holdVelNorth;
    private double accelEast;
    private double accelNorth;

    PositionController(double headingDeg, CopterParameters params, WindGusts wind) {
        this.headingDeg = ((headingDeg % 360) + 360) % 360;
        this.params = params;
        this.wind = wind;
        this.holdDecelMps2 = params.stopDecelMps2();
    }

    double eastM() {
        return east;
    }

    double northM() {
        return north;
    }

    double upM() {
        return up;
    }

    double velEastMps() {
        return velEast;
    }

    double velNorthMps() {
        return velNorth;
    }

    double velUpMps() {
        return velUp;
    }

    double groundSpeedMps() {
        return Math.hypot(velEast, velNorth);
    }

    double headingDeg() {
        return headingDeg;
    }

    double targetUpM() {
        return targetUp;
    }

    /** To the track's destination, or to the point held. */
    double horizontalDistanceToTargetM() {
        return tracking ? Math.hypot(track.destinationEastM() - east, track.destinationNorthM() - north)
                : Math.hypot(targetEast - east, targetNorth - north);
    }

    /** Whether the track's destination counts as reached ({@link WaypointTrack#reached}); false when not on one. */
    boolean destinationReached() {
        return tracking && track.reached(east, north, params.si(CopterParam.WPNAV_RADIUS));
    }

    double altitudeErrorM() {
        return Math.abs(targetUp - up);
    }

    // ---------------------------------------------------------------- what to fly

    /**
     * Flies a track to a point at its altitude: from where the last track's target point is when one is being flown
     * (as AC_WPNav chains waypoints), else from where the copter is.
     *
     * @param fast whether the point is passed at speed, counting as reached when the target gets there; else the
     *             copter stops there
     */
    void flyTo(double eastM, double northM, double upM, boolean fast) {
        double fromEast = tracking ? track.targetEastM() : east;
        double fromNorth = tracking ? track.targetNorthM() : north;
        track.start(fromEast, fromNorth, eastM, northM, fast, velEast, velNorth, params.si(CopterParam.WPNAV_SPEED));
        tracking = true;
        lastAskedVelocity = null; // 3.5 freezes the feed-forward across a new destination
        stop = null;
        steerToPoint = false;
        targetUp = upM;
        vertical = Vertical.ALTITUDE;
    }

    /** Stops at the track's destination instead of passing it (a hold time or the end of the mission follows). */
    void stopAtTarget() {
        track.stopAtDestination();
    }

    /** Holds the point where the copter would stop from its current velocity at the given deceleration. */
    void holdStoppingPoint(double decelMps2) {
        double speed = Math.hypot(velEast, velNorth);
        double k = speed / (2 * decelMps2);
        tracking = false;
        stop = null;
        steerToPoint = true;
        targetEast = east + velEast * k;
        targetNorth = north + velNorth * k;
        holdDecelMps2 = decelMps2;
    }

    /** No horizontal target (STABILIZE, ALT_HOLD): the velocity decays at the given deceleration. */
    void releaseHorizontal(double decelMps2) {
        tracking = false;
        steerToPoint = false;
        holdDecelMps2 = decelMps2;
    }

    /**
     * Starts a LOITER/POSHOLD or BRAKE stop from the current position and velocity; until it takes over, after
     * {@link #STOP_LATENCY_NANOS}, the copter flies on as it was.
     */
    void startStop(StopController kind, long nowNanos) {
        stop = kind;
        tracking = false;
        stopStartNanos = nowNanos + STOP_LATENCY_NANOS;
        double speed = Math.hypot(velEast, velNorth);
        double k = kind.coasts() && speed > kind.coastSpeedMps() ? kind.coastSpeedMps() / speed : 1;
        holdEast = east + velEast * STOP_LATENCY_NANOS / 1e9;
        holdNorth = north + velNorth * STOP_LATENCY_NANOS / 1e9;
        holdVelEast = kind.coasts() ? velEast * k : 0;
        holdVelNorth = kind.coasts() ? velNorth * k : 0;
        accelEast = 0;
        accelNorth = 0;
    }

    /** Ends a LOITER/BRAKE stop: every mode change does, before the new mode sets up what to fly. */
    void clearStop() {
        stop = null;
    }

    void holdAltitude(double upM) {
        vertical = Vertical.ALTITUDE;
        targetUp = upM;
    }

    /**
     * LAND: down at WPNAV_SPEED_DN, easing into LAND_SPEED below LAND_ALT_LOW, after {@link #DESCENT_LATENCY_NANOS}.
     */
    void descend(long nowNanos) {
        vertical = Vertical.DESCEND;
        descentStartNanos = nowNanos + DESCENT_LATENCY_NANOS;
    }

    /** The climb rate follows the throttle stick (LOITER, ALT_HOLD, STABILIZE). */
    void climbByPilot() {
        vertical = Vertical.PILOT;
    }

    /** Whether an armed copter on the ground is asked to lift off. */
    boolean wantsLiftOff(double pilotClimbMps) {
        return (vertical == Vertical.ALTITUDE && targetUp > LIFT_OFF_TARGET_M)
                || (vertical == Vertical.PILOT && pilotClimbMps > 0);
    }

    /** Disarmed, landed or on the ground: no motion and nothing left of the controllers' state. */
    void stopMoving() {
        accelEast = 0;
        accelNorth = 0;
        lastAskedVelocity = null;
        velEast = 0;
        velNorth = 0;
        velUp = 0;
    }

    // ---------------------------------------------------------------- physics

    /**
     * Integrates one step in the air.
     *
     * @param pilotClimbMps the climb rate the throttle stick asks for
     * @return whether the copter touched down in this step
     */
    boolean step(double dt, long nowNanos, double pilotClimbMps) {
        steerHorizontally(dt, nowNanos);
        steerVertically(dt, nowNanos, pilotClimbMps);
        double[] drift = wind.step(dt);
        east += (velEast + drift[0]) * dt;
        north += (velNorth + drift[1]) * dt;
        up += velUp * dt;
        if (Math.hypot(velEast, velNorth) > HEADING_FROM_TRACK_MPS) {
            headingDeg = (Math.toDegrees(Math.atan2(velEast, velNorth)) + 360) % 360;
        }
        if (up <= 0 && velUp <= 0) {
            up = 0;
            stopMoving();
            wind.landed();
            return true;
        }
        return false;
    }

    private void steerHorizontally(double dt, long nowNanos) {
        if (stop != null) {
            steerStop(dt, nowNanos);
            return;
        }
        if (tracking) {
            steerTrack(dt);
            return;
        }
        double accel = params.si(CopterParam.WPNAV_ACCEL);
        double decel = holdDecelMps2;
        if (!steerToPoint) {
            applyHorizontal(0, 0, 0, accel, decel, dt);
            return;
        }
        double de = targetEast - east;
        double dn = targetNorth - north;
        double d = Math.hypot(de, dn);
        if (d < 1e-6) {
            applyHorizontal(0, 0, 0, accel, decel, dt);
            return;
        }
        double speed = Math.min(Math.sqrt(2 * decel * d), POS_KP * d);
        applyHorizontal(speed, de / d, dn / d, accel, decel, dt);
    }

    /**
     * On a track: the target point moves on, the square-root controller asks for a velocity toward it (its distance
     * capped at the leash, as AC_PosControl does) and the airframe follows that velocity as SITL's does.
     */
    private void steerTrack(double dt) {
        double speedMps = params.si(CopterParam.WPNAV_SPEED);
        double accelMps2 = params.si(CopterParam.WPNAV_ACCEL);
        track.advance(east, north, velEast, velNorth, dt, speedMps, accelMps2);
        double de = track.targetEastM() - east;
        double dn = track.targetNorthM() - north;
        double d = Math.hypot(de, dn);
        double asked = d < 1e-9 ? 0 : WaypointTrack.sqrtControllerMps(Math.min(d, WaypointTrack.leashM(speedMps,
                accelMps2)), accelMps2);
        double[] askedVelocity = d < 1e-9 ? new double[] {0, 0} : new double[] {asked * de / d, asked * dn / d};
        double[] last = lastAskedVelocity == null ? askedVelocity : lastAskedVelocity;
        double gapGainPerS = TRACK_GAP_CLOSING_MPS2 / speedMps;
        double[] accel = limit(TRACK_FEED_FORWARD * (askedVelocity[0] - last[0]) / dt
                        + gapGainPerS * (askedVelocity[0] - velEast),
                TRACK_FEED_FORWARD * (askedVelocity[1] - last[1]) / dt
                        + gapGainPerS * (askedVelocity[1] - velNorth), MAX_LEAN_ACCEL_MPS2);
        lastAskedVelocity = askedVelocity;
        velEast += accel[0] * dt;
        velNorth += accel[1] * dt;
    }

    /** Follows the LOITER/BRAKE hold point ({@link StopController}); until the switch the copter flies on. */
    private void steerStop(double dt, long nowNanos) {
        if (nowNanos < stopStartNanos) {
            return;
        }
        if (stop.coasts()) {
            double speed = Math.hypot(holdVelEast, holdVelNorth);
            if (speed > 0) {
                double slowed = Math.max(0, speed - Math.max(stop.dragPerS() * speed, stop.minDecelMps2()) * dt);
                holdVelEast *= slowed / speed;
                holdVelNorth *= slowed / speed;
            }
            holdEast += holdVelEast * dt;
            holdNorth += holdVelNorth * dt;
        }
        double posGain = stop.posGainPerS();
        double velGain = stop.velGainPerS();
        double[] wanted = limit(velGain * (holdVelEast + posGain * (holdEast - east) - velEast),
                velGain * (holdVelNorth + posGain * (holdNorth - north) - velNorth), stop.maxAccelMps2());
        double[] change = limit(wanted[0] - accelEast, wanted[1] - accelNorth, stop.jerkMps3() * dt);
        accelEast += change[0];
        accelNorth += change[1];
        velEast += accelEast * dt;
        velNorth += accelNorth * dt;
    }

    /** The vector (x, y) shortened to at most the given length. */
    private static double[] limit(double x, double y, double max) {
        double len = Math.hypot(x, y);
        double k = len > max ? max / len : 1;
        return new double[] {x * k, y * k};
    }

    /** Moves the velocity toward a speed along a direction: speed changes and turns are each rate-limited. */
    private void applyHorizontal(double targetSpeed, double dirEast, double dirNorth, double accel, double decel,
                                 double dt) {
        double speed = Math.hypot(velEast, velNorth);
        if (speed < 0.05) {
            double s = speed + Math.max(0, Math.min(accel * dt, targetSpeed - speed));
            velEast = s * dirEast;
            velNorth = s * dirNorth;
            return;
        }
        double ue = velEast / speed;
        double un = velNorth / speed;
        double angle = Math.atan2(ue * dirNorth - un * dirEast, ue * dirEast + un * dirNorth);
        double maxTurn = LATERAL_ACCEL_MPS2 * dt / speed;
        double turn = Math.max(-maxTurn, Math.min(maxTurn, angle));
        // positive angle: the target lies counter-clockwise (seen from above) of the velocity
        double cos = Math.cos(turn);
        double sin = Math.sin(turn);
        double ne = ue * cos - un * sin;
        double nn = ue * sin + un * cos;
        double wanted = Math.abs(angle) > Math.PI / 2 ? 0 : targetSpeed;
        double s = speed + Math.max(-decel * dt, Math.min(accel * dt, wanted - speed));
        velEast = s * ne;
        velNorth = s * nn;
    }

    private void steerVertically(double dt, long nowNanos, double pilotClimbMps) {
        double wanted;
        double accel;
        switch (vertical) {
            case ALTITUDE -> {
                accel = params.si(CopterParam.WPNAV_ACCEL_Z);
                double err = targetUp - up;
                double rate = Math.min(POS_KP * Math.abs(err), Math.sqrt(2 * accel * Math.abs(err)));
                wanted = Math.max(-params.si(CopterParam.WPNAV_SPEED_DN),
                        Math.min(params.si(CopterParam.WPNAV_SPEED_UP), Math.copySign(rate, err)));
            }
            case DESCEND -> {
                accel = params.si(CopterParam.PILOT_ACCEL_Z);
                double low = params.si(CopterParam.LAND_ALT_LOW);
                double landSpeed = params.si(CopterParam.LAND_SPEED);
                double fast = params.si(CopterParam.WPNAV_SPEED_DN);
                wanted = nowNanos < descentStartNanos ? 0
                        : up > low ? -Math.max(landSpeed, Math.min(fast, POS_KP * (up - low))) : -landSpeed;
            }
            default -> {
                accel = params.si(CopterParam.PILOT_ACCEL_Z);
                wanted = pilotClimbMps;
            }
        }
        velUp += Math.max(-accel * dt, Math.min(accel * dt, wanted - velUp));
    }
}
