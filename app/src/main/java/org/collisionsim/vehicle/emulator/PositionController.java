package org.collisionsim.vehicle.emulator;

/**
 * The copter's motion (ArduCopter's AC_WPNav and AC_PosControl, with the airframe reduced to a point): where it is,
 * how fast it moves, and how it flies toward what the modes and the navigator ask of it. It flies a straight 3-D
 * track to a destination ({@link WaypointTrack}: chasing a target point with the square-root controller, its
 * altitude riding on the target's), follows a velocity (GUIDED's velocity controller), holds a stopping point,
 * follows a LOITER/BRAKE hold point, or lets the velocity decay; vertically it also holds an altitude, descends to
 * land, or climbs at the pilot's rate. Positions are in the {@link LocalFrame}. Figures and where they come from:
 * docs/emulator-fidelity.md.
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
    /** AC_PosControl keeps its vertical stopping point within this above and below the copter. */
    private static final double STOPPING_UP_MAX_M = 3.0;
    private static final double STOPPING_DOWN_MAX_M = 2.0;
    /** An altitude target above this makes an armed copter on the ground lift off. */
    private static final double LIFT_OFF_TARGET_M = 0.5;

    /**
     * AC_PosControl's limit on the speed a position error adds to a velocity that is being followed (its
     * POSCONTROL_VEL_XY_MAX_FROM_POS_ERR).
     */
    private static final double VELOCITY_PULL_MAX_MPS = 2.0;
    /**
     * How SITL 3.5.7's copter follows a commanded velocity (GUIDED), fitted to its answers to one vx = 3 m/s, to
     * vy = -3 m/s at 2 Hz and to vx = 8 m/s from a 5 m/s cruise (docs/emulator-fidelity.md, "Orders in flight"):
     * the velocity it flies passes three first-order lags of this time constant (the lean building up: nothing for
     * some 0.5 s, then about 1.3 m/s², overshooting a single command's 3 m/s by 0.45 m/s) ...
     */
    private static final double VELOCITY_LAG_S = 0.3;
    /**
     * ... and the pull toward the position target grows by this per metre of error: fitted with the lags, weaker
     * than 3.5's POS_XY_P of 1/s.
     */
    private static final double VELOCITY_PULL_PER_S = 0.6;

    /**
     * What the copter flies horizontally when no LOITER/BRAKE stop is under way: a track, a point held, nothing (the
     * velocity decays), or a velocity.
     */
    private enum Horizontal { TRACK, POINT, RELEASED, VELOCITY }

    private enum Vertical { PILOT, ALTITUDE, DESCEND, VELOCITY }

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
    private Horizontal horizontal = Horizontal.RELEASED;
    /** The velocity the square-root controller asked for at the last step on the track (null: none yet). */
    private double[] lastAskedVelocity;
    private Vertical vertical = Vertical.PILOT;
    /** The point held, or the position target a followed velocity moves on. */
    private double targetEast;
    private double targetNorth;
    private double targetUp;
    /** A followed velocity: the one commanded, and the one the position target moves at, which ramps toward it. */
    private double commandedEastMps;
    private double commandedNorthMps;
    private double commandedUpMps;
    private double desiredEastMps;
    private double desiredNorthMps;
    private double desiredUpMps;
    /** The velocity asked of the airframe after the first and the second of its {@link #VELOCITY_LAG_S} lags. */
    private final double[] laggedOnce = new double[2];
    private final double[] laggedTwice = new double[2];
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
        return horizontal == Horizontal.TRACK
                ? Math.hypot(track.destination().eastM() - east, track.destination().northM() - north)
                : Math.hypot(targetEast - east, targetNorth - north);
    }

    /** Whether the track's destination counts as reached ({@link WaypointTrack#reached}); false when not on one. */
    boolean destinationReached() {
        return horizontal == Horizontal.TRACK && track.reached(here(), params.si(CopterParam.WPNAV_RADIUS));
    }

    double altitudeErrorM() {
        return Math.abs(targetUp - up);
    }

    // ---------------------------------------------------------------- what to fly

    /**
     * Flies a straight 3-D track to a point: from where the last track's target point is when one is being flown
     * (as AC_WPNav chains waypoints), else from the position controller's stopping point (where the copter is, when
     * it hovers); the altitude target rides on the track's target point.
     *
     * @param fast whether the point is passed at speed, counting as reached when the target gets there; else the
     *             copter stops there
     */
    void flyTo(double eastM, double northM, double upM, boolean fast) {
        LocalPoint from = horizontal == Horizontal.TRACK
                ? new LocalPoint(track.targetEastM(), track.targetNorthM(), track.targetUpM()) : stoppingPoint();
        track.start(from, new LocalPoint(eastM, northM, upM), fast, velEast, velNorth, velUp,
                params.si(CopterParam.WPNAV_SPEED));
        horizontal = Horizontal.TRACK;
        lastAskedVelocity = null; // 3.5 freezes the feed-forward across a new destination
        stop = null;
        targetUp = from.upM();
        vertical = Vertical.ALTITUDE;
    }

    /** Climbs or descends to an altitude over the point where the copter is (a take-off). */
    void climbHere(double upM) {
        holdPoint(east, north, params.stopDecelMps2());
        holdAltitude(upM);
    }

    /**
     * Follows a velocity (east, north, up; GUIDED's velocity controller, 3.5's update_vel_controller_xyz): a position
     * target starts where the copter is and moves at a velocity that starts at the copter's and ramps toward the
     * commanded one at WPNAV_ACCEL horizontally and PILOT_ACCEL_Z vertically; the copter follows that velocity, plus
     * a pull toward the position target (at most 2 m/s horizontally, PILOT_VELZ_MAX vertically), horizontally with
     * SITL's lag ({@link #VELOCITY_LAG_S}). A new command while following only changes the commanded velocity; a
     * command of zero stops the copter and holds the position target where it ends up. The heading stays as it was.
     */
    void flyVelocity(double eastMps, double northMps, double upMps) {
        if (horizontal != Horizontal.VELOCITY) {
            horizontal = Horizontal.VELOCITY;
            stop = null;
            vertical = Vertical.VELOCITY;
            laggedOnce[0] = laggedTwice[0] = velEast;
            laggedOnce[1] = laggedTwice[1] = velNorth;
            targetEast = east;
            targetNorth = north;
            targetUp = up;
            desiredEastMps = velEast;
            desiredNorthMps = velNorth;
            desiredUpMps = velUp;
        }
        commandedEastMps = eastMps;
        commandedNorthMps = northMps;
        commandedUpMps = upMps;
    }

    /** Stops at the track's destination instead of passing it (a hold time or the end of the mission follows). */
    void stopAtTarget() {
        track.stopAtDestination();
    }

    /** Holds the point where the copter would stop from its current velocity at the given deceleration. */
    void holdStoppingPoint(double decelMps2) {
        double k = Math.hypot(velEast, velNorth) / (2 * decelMps2);
        holdPoint(east + velEast * k, north + velNorth * k, decelMps2);
    }

    /** No horizontal target (STABILIZE, ALT_HOLD): the velocity decays at the given deceleration. */
    void releaseHorizontal(double decelMps2) {
        horizontal = Horizontal.RELEASED;
        holdDecelMps2 = decelMps2;
    }

    /**
     * Starts a LOITER/POSHOLD or BRAKE stop from the current position and velocity; until it takes over, after
     * {@link #STOP_LATENCY_NANOS}, the copter flies on as it was.
     */
    void startStop(StopController kind, long nowNanos) {
        stop = kind;
        // what is left to fly should the stop end without a new mode setting up its own (FlightModes.setMode)
        if (horizontal != Horizontal.POINT) {
            horizontal = Horizontal.RELEASED;
        }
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

    /**
     * Whether an armed copter on the ground is asked to lift off: a track whose destination is up in the air (its
     * target point then climbs along the line from the ground), an altitude above the ground, the pilot's stick; a
     * followed velocity never lifts off (3.5's velocity controller idles on the ground until a take-off).
     */
    boolean wantsLiftOff(double pilotClimbMps) {
        double goalUp = horizontal == Horizontal.TRACK ? track.destination().upM() : targetUp;
        return (vertical == Vertical.ALTITUDE && goalUp > LIFT_OFF_TARGET_M)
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
        // a followed velocity does not turn the nose (SITL kept its heading flying north, then west, in GUIDED)
        if (horizontal != Horizontal.VELOCITY && Math.hypot(velEast, velNorth) > HEADING_FROM_TRACK_MPS) {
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

    private LocalPoint here() {
        return new LocalPoint(east, north, up);
    }

    /**
     * 3.5's stopping point as a new leg sees it (AC_PosControl's, at the waypoint limits AC_WPNav has just set):
     * ahead along the velocity by the square-root controller's stopping distance at WPNAV_ACCEL, no further than the
     * horizontal leash, and up or down by the one at WPNAV_ACCEL_Z, within 3 m up and 2 m down. SITL, resuming AUTO
     * while climbing at 2.4 m/s, rose 2.4 m more before descending along the leg.
     */
    private LocalPoint stoppingPoint() {
        WaypointTrack.Limits limits = wpnav();
        double speed = Math.hypot(velEast, velNorth);
        double ahead = speed < 1e-9 ? 0
                : Math.min(limits.leashXyM(), WaypointTrack.stoppingDistanceM(speed, limits.accelMps2())) / speed;
        double rise = Math.copySign(WaypointTrack.stoppingDistanceM(Math.abs(velUp), limits.accelZMps2()), velUp);
        return new LocalPoint(east + velEast * ahead, north + velNorth * ahead,
                up + Math.max(-STOPPING_DOWN_MAX_M, Math.min(STOPPING_UP_MAX_M, rise)));
    }

    private void holdPoint(double eastM, double northM, double decelMps2) {
        horizontal = Horizontal.POINT;
        stop = null;
        targetEast = eastM;
        targetNorth = northM;
        holdDecelMps2 = decelMps2;
    }

    private WaypointTrack.Limits wpnav() {
        return new WaypointTrack.Limits(params.si(CopterParam.WPNAV_SPEED), params.si(CopterParam.WPNAV_ACCEL),
                params.si(CopterParam.WPNAV_SPEED_UP), params.si(CopterParam.WPNAV_SPEED_DN),
                params.si(CopterParam.WPNAV_ACCEL_Z));
    }

    private void steerHorizontally(double dt, long nowNanos) {
        if (stop != null) {
            steerStop(dt, nowNanos);
            return;
        }
        switch (horizontal) {
            case TRACK -> steerTrack(dt);
            case VELOCITY -> steerVelocity(dt);
            case POINT -> steerToPoint(dt);
            case RELEASED -> applyHorizontal(0, 0, 0, params.si(CopterParam.WPNAV_ACCEL), holdDecelMps2, dt);
        }
    }

    private void steerToPoint(double dt) {
        double accel = params.si(CopterParam.WPNAV_ACCEL);
        double decel = holdDecelMps2;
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
     * On a track: the target point moves on, the square-root controller asks for a velocity toward it horizontally
     * (its distance capped at the leash, as AC_PosControl does) and the airframe follows that velocity as SITL's
     * does; the altitude target is the target point's.
     */
    private void steerTrack(double dt) {
        WaypointTrack.Limits limits = wpnav();
        track.advance(here(), velEast, velNorth, velUp, dt, limits);
        targetUp = track.targetUpM();
        double de = track.targetEastM() - east;
        double dn = track.targetNorthM() - north;
        double d = Math.hypot(de, dn);
        double asked = d < 1e-9 ? 0
                : WaypointTrack.sqrtControllerMps(Math.min(d, limits.leashXyM()), limits.accelMps2());
        double[] askedVelocity = d < 1e-9 ? new double[] {0, 0} : new double[] {asked * de / d, asked * dn / d};
        double[] last = lastAskedVelocity == null ? askedVelocity : lastAskedVelocity;
        double gapGainPerS = TRACK_GAP_CLOSING_MPS2 / limits.speedMps();
        double[] accel = limit(TRACK_FEED_FORWARD * (askedVelocity[0] - last[0]) / dt
                        + gapGainPerS * (askedVelocity[0] - velEast),
                TRACK_FEED_FORWARD * (askedVelocity[1] - last[1]) / dt
                        + gapGainPerS * (askedVelocity[1] - velNorth), MAX_LEAN_ACCEL_MPS2);
        lastAskedVelocity = askedVelocity;
        velEast += accel[0] * dt;
        velNorth += accel[1] * dt;
    }

    /**
     * Following a velocity: the velocity the position target moves at ramps toward the commanded one at WPNAV_ACCEL
     * (3.5's guided velocity limits), the target moves on (no further than the leash from the copter, as
     * AC_PosControl keeps it), and the airframe follows that velocity plus the pull toward the target through its
     * lags.
     */
    private void steerVelocity(double dt) {
        double accelMps2 = params.si(CopterParam.WPNAV_ACCEL);
        double[] ramp = limit(commandedEastMps - desiredEastMps, commandedNorthMps - desiredNorthMps, accelMps2 * dt);
        desiredEastMps += ramp[0];
        desiredNorthMps += ramp[1];
        double[] error = limit(targetEast + desiredEastMps * dt - east, targetNorth + desiredNorthMps * dt - north,
                WaypointTrack.leashM(params.si(CopterParam.WPNAV_SPEED), accelMps2));
        targetEast = east + error[0];
        targetNorth = north + error[1];
        double[] pull = limit(VELOCITY_PULL_PER_S * error[0], VELOCITY_PULL_PER_S * error[1], VELOCITY_PULL_MAX_MPS);
        double k = dt / VELOCITY_LAG_S;
        double[] asked = {desiredEastMps + pull[0], desiredNorthMps + pull[1]};
        for (int axis = 0; axis < 2; axis++) {
            laggedOnce[axis] += (asked[axis] - laggedOnce[axis]) * k;
            laggedTwice[axis] += (laggedOnce[axis] - laggedTwice[axis]) * k;
        }
        double[] accel = limit((laggedTwice[0] - velEast) / VELOCITY_LAG_S,
                (laggedTwice[1] - velNorth) / VELOCITY_LAG_S, MAX_LEAN_ACCEL_MPS2);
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
                wanted = Math.max(-params.si(CopterParam.WPNAV_SPEED_DN),
                        Math.min(params.si(CopterParam.WPNAV_SPEED_UP), climbToward(targetUp - up, accel)));
            }
            case VELOCITY -> {
                // 3.5 limits the pull toward the altitude target, not the commanded climb rate (SITL climbed at
                // 3.9 m/s when asked for 4)
                accel = params.si(CopterParam.PILOT_ACCEL_Z);
                desiredUpMps += Math.max(-accel * dt, Math.min(accel * dt, commandedUpMps - desiredUpMps));
                targetUp += desiredUpMps * dt;
                double pullMax = params.si(CopterParam.PILOT_VELZ_MAX);
                wanted = desiredUpMps + Math.max(-pullMax, Math.min(pullMax, climbToward(targetUp - up, accel)));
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

    /** The climb rate toward an altitude {@code errorM} above (negative: below), which can stop there at accel. */
    private static double climbToward(double errorM, double accelMps2) {
        double e = Math.abs(errorM);
        return Math.copySign(Math.min(POS_KP * e, Math.sqrt(2 * accelMps2 * e)), errorM);
    }
}
