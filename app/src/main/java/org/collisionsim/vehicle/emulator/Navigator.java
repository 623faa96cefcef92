package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.common.MissionItemReached;
import org.collisionsim.mission.MissionItem;

/**
 * What the copter is working on and when it is done (ArduCopter's mode_auto / mode_guided / mode_rtl / mode_land
 * logic above the position controller): take-offs, guided go-tos and velocities, RTL and LAND, and the mission flown
 * in AUTO, item by item, with MISSION_ITEM_REACHED and MISSION_CURRENT as SITL sends them. As in 3.5, every leg is a
 * straight 3-D line to the item at its altitude, from the last leg's target point or, when none was being flown,
 * from where the copter stops ({@link PositionController#flyTo}), and a waypoint without a hold time is "fast":
 * passed at speed, reached when the track's target gets there
 * ({@link WaypointTrack}); the landing that follows a mission's last waypoint stops the copter as BRAKE does and
 * descends at once, and the copter disarms as soon as it has landed (3.5's mission end), as in LAND mode. The item a
 * leg flies to is the one loaded when the leg started: a mission uploaded again on the way changes the next legs,
 * not this one.
 */
final class Navigator {

    private static final long SECOND_NANOS = 1_000_000_000L;
    /** A take-off or guided go-to has reached its altitude within this. */
    private static final double ALTITUDE_REACHED_M = 0.5;
    /**
     * A guided velocity is flown for this long after the last one came, then the copter stops (3.5's
     * GUIDED_POSVEL_TIMEOUT_MS; SITL flew a single command for about 3 s).
     */
    private static final long VELOCITY_TIMEOUT_NANOS = 3_000_000_000L;
    private static final int FRAME_GLOBAL = 0;
    private static final int FRAME_GLOBAL_INT = 5;

    private enum Task {
        NONE, GUIDED_TAKEOFF, GUIDED_GOTO, GUIDED_VELOCITY, MISSION_NAV, MISSION_TAKEOFF, MISSION_HOLD, MISSION_LOITER,
        MISSION_LAND_APPROACH, MISSION_LANDING, MISSION_LANDED, MISSION_DONE, LAND, RTL_CLIMB, RTL_RETURN, RTL_LAND
    }

    private final CopterParameters params;
    private final PositionController position;
    private final MissionServer mission;
    private final LandDetector ground;
    private final LocalFrame frame;
    private final Outbox outbox;
    private Task task = Task.NONE;
    /** The mission item the current leg flies to, as it was when the leg started. */
    private MissionItem flying;
    private int lastReachedSeq = -1;
    private long holdUntilNanos;
    private long velocityUntilNanos;

    Navigator(CopterParameters params, PositionController position, MissionServer mission, LandDetector ground,
              LocalFrame frame, Outbox outbox) {
        this.params = params;
        this.position = position;
        this.mission = mission;
        this.ground = ground;
        this.frame = frame;
        this.outbox = outbox;
    }

    /** The last MISSION_ITEM_REACHED seq, or -1. */
    int lastReachedSeq() {
        return lastReachedSeq;
    }

    /**
     * Whether the copter disarms as soon as it has landed, as LAND mode does: RTL's landing, and a mission that ended
     * with its landing (3.5 disarms at the mission's end when on the ground, without DISARM_DELAY).
     */
    boolean disarmsOnLanding() {
        return task == Task.RTL_LAND || task == Task.MISSION_LANDED;
    }

    /**
     * Whether the mission flown in AUTO has come to its end (3.5's mission complete): MISSION_SET_CURRENT then only
     * changes the current item, the copter does not move.
     */
    boolean missionEnded() {
        return task == Task.MISSION_DONE || task == Task.MISSION_LANDED;
    }

    /** A mode without a task of its own (STABILIZE, LOITER, BRAKE, a GUIDED hold). */
    void idle() {
        task = Task.NONE;
    }

    void guidedTakeOff(double altM) {
        position.climbHere(altM);
        task = Task.GUIDED_TAKEOFF;
    }

    /** MISSION_ITEM with current = 2. */
    void guidedGoTo(MissionItem item) {
        guidedGoTo(local(item));
    }

    /** A guided go-to (SET_POSITION_TARGET_* with a position, or MISSION_ITEM current = 2): a 3-D leg there. */
    void guidedGoTo(LocalPoint p) {
        position.flyTo(p.eastM(), p.northM(), p.upM(), false);
        task = Task.GUIDED_GOTO;
    }

    /**
     * A guided velocity (east, north, up) replaces the one flown at once; {@link #VELOCITY_TIMEOUT_NANOS} after the
     * last one the copter brakes to a stop and holds where it stopped.
     */
    void guidedVelocity(double eastMps, double northMps, double upMps, long nowNanos) {
        position.flyVelocity(eastMps, northMps, upMps);
        velocityUntilNanos = nowNanos + VELOCITY_TIMEOUT_NANOS;
        task = Task.GUIDED_VELOCITY;
    }

    void land(long nowNanos) {
        descendHere(Task.LAND, nowNanos);
    }

    /** RTL (mode or mission item): stop, climb to RTL_ALT if lower, fly home, land. */
    void returnToLaunch() {
        position.holdStoppingPoint(params.stopDecelMps2());
        position.holdAltitude(Math.max(position.upM(), params.si(CopterParam.RTL_ALT)));
        task = Task.RTL_CLIMB;
    }

    /**
     * Starts the mission at an item: items that are not navigation commands run at once, and the loop stops at the
     * next navigation item (reported with MISSION_CURRENT) or at the end of the mission.
     */
    void startMission(int seq, long nowNanos) {
        for (int s = seq; s < mission.size(); s++) {
            mission.setCurrentSeq(s);
            MissionItem item = mission.item(s);
            flying = item;
            switch (item.command()) {
                case MavCmdId.NAV_WAYPOINT, MavCmdId.NAV_LOITER_TIME, MavCmdId.NAV_LOITER_UNLIM,
                        MavCmdId.NAV_SPLINE_WAYPOINT -> {
                    LocalPoint p = local(item);
                    position.flyTo(p.eastM(), p.northM(), p.upM(), fast(item));
                    task = Task.MISSION_NAV;
                    mission.sendCurrent();
                    return;
                }
                case MavCmdId.NAV_TAKEOFF -> {
                    position.climbHere(Math.max(relativeAltM(item), position.upM()));
                    task = Task.MISSION_TAKEOFF;
                    mission.sendCurrent();
                    return;
                }
                case MavCmdId.NAV_LAND -> {
                    if (item.latDeg() != 0 || item.lonDeg() != 0) {
                        LocalPoint p = local(item);
                        position.flyTo(p.eastM(), p.northM(), position.upM(), false);
                        task = Task.MISSION_LAND_APPROACH;
                    } else {
                        descendHere(Task.MISSION_LANDING, nowNanos);
                    }
                    mission.sendCurrent();
                    return;
                }
                case MavCmdId.NAV_RETURN_TO_LAUNCH -> {
                    returnToLaunch();
                    mission.sendCurrent();
                    return;
                }
                case MavCmdId.DO_CHANGE_SPEED -> params.setMissionSpeed(item.param2());
                default -> {
                    // other DO_ commands have no effect on flight here
                }
            }
        }
        missionDone();
    }

    /** After each physics step: decides whether the task is done and what comes next. */
    void progress(long nowNanos) {
        double radius = params.si(CopterParam.WPNAV_RADIUS);
        double horizontal = position.horizontalDistanceToTargetM();
        boolean altitudeReached = position.altitudeErrorM() < ALTITUDE_REACHED_M;
        switch (task) {
            case GUIDED_TAKEOFF -> {
                if (altitudeReached) {
                    task = Task.NONE;
                }
            }
            case GUIDED_GOTO -> {
                if (position.destinationReached() && altitudeReached) {
                    task = Task.NONE;
                }
            }
            case GUIDED_VELOCITY -> {
                if (nowNanos > velocityUntilNanos) {
                    position.flyVelocity(0, 0, 0);
                    task = Task.NONE;
                }
            }
            case MISSION_NAV -> {
                if (position.destinationReached()) {
                    itemReached(nowNanos);
                }
            }
            case MISSION_TAKEOFF -> {
                if (altitudeReached) {
                    itemReached(nowNanos);
                }
            }
            case MISSION_HOLD -> {
                if (nowNanos >= holdUntilNanos) {
                    advance(nowNanos);
                }
            }
            case MISSION_LAND_APPROACH -> {
                if (horizontal <= radius) {
                    descendHere(Task.MISSION_LANDING, nowNanos);
                }
            }
            case RTL_CLIMB -> {
                if (altitudeReached) {
                    task = Task.RTL_RETURN;
                    position.flyTo(0, 0, position.targetUpM(), false);
                }
            }
            case RTL_RETURN -> {
                if (horizontal <= radius) {
                    descendHere(Task.RTL_LAND, nowNanos);
                }
            }
            case MISSION_LANDING -> {
                if (ground.onGround()) {
                    itemReached(nowNanos);
                }
            }
            default -> {
            }
        }
    }

    /**
     * 3.5 lands at its loiter stopping point, which from speed stops about as hard as BRAKE (SITL: from 9.8 m/s in
     * 1.8 s and 10 m), descending at once.
     */
    private void descendHere(Task landingTask, long nowNanos) {
        position.startStop(StopController.BRAKE, nowNanos);
        position.descend(nowNanos);
        task = landingTask;
    }

    private void itemReached(long nowNanos) {
        int seq = mission.currentSeq();
        lastReachedSeq = seq;
        outbox.send(MissionItemReached.builder().seq(seq).build());
        MissionItem item = flying;
        boolean holds = item.command() == MavCmdId.NAV_WAYPOINT || item.command() == MavCmdId.NAV_LOITER_TIME;
        if (item.command() == MavCmdId.NAV_LOITER_UNLIM) {
            task = Task.MISSION_LOITER;
            position.stopAtTarget();
        } else if (holds && item.param1() > 0) {
            // param1 of a waypoint is its hold time in seconds
            task = Task.MISSION_HOLD;
            position.stopAtTarget();
            holdUntilNanos = nowNanos + (long) (item.param1() * SECOND_NANOS);
        } else if (task == Task.MISSION_LANDING) {
            task = Task.MISSION_LANDED;
        } else {
            advance(nowNanos);
        }
    }

    private void advance(long nowNanos) {
        if (mission.currentSeq() + 1 < mission.size()) {
            startMission(mission.currentSeq() + 1, nowNanos);
        } else {
            missionDone();
        }
    }

    /**
     * End of mission without a landing: hold where the copter stops at WPNAV_ACCEL (3.5 loiters at the position
     * controller's stopping point, about a leash ahead: so near the last waypoint, which was reached a leash short).
     */
    private void missionDone() {
        task = Task.MISSION_DONE;
        if (!ground.onGround()) {
            position.holdStoppingPoint(params.si(CopterParam.WPNAV_ACCEL));
            position.holdAltitude(position.upM());
        }
    }

    /** 3.5 flies every NAV_WAYPOINT without a hold time as a fast waypoint, the last one before a landing too. */
    private static boolean fast(MissionItem item) {
        return item.command() == MavCmdId.NAV_WAYPOINT && item.param1() <= 0;
    }

    /** Where an item is in the local frame; latitude/longitude 0 and a relative altitude 0 mean "where I am". */
    private LocalPoint local(MissionItem item) {
        boolean here = item.latDeg() == 0 && item.lonDeg() == 0;
        double e = here ? position.eastM() : frame.eastM(item.lonDeg());
        double n = here ? position.northM() : frame.northM(item.latDeg());
        double u = item.altM() == 0 && isRelativeFrame(item.frame()) ? position.upM() : relativeAltM(item);
        return new LocalPoint(e, n, u);
    }

    private double relativeAltM(MissionItem item) {
        return isRelativeFrame(item.frame()) ? item.altM() : item.altM() - frame.home().altM();
    }

    private static boolean isRelativeFrame(int frame) {
        return frame != FRAME_GLOBAL && frame != FRAME_GLOBAL_INT;
    }
}
