package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.common.MissionItemReached;
import org.collisionsim.mission.MissionItem;

/**
 * What the copter is working on and when it is done (ArduCopter's mode_auto / mode_guided / mode_rtl / mode_land
 * logic above the position controller): take-offs, guided go-tos, RTL and LAND, and the mission flown in AUTO, item
 * by item, with MISSION_ITEM_REACHED and MISSION_CURRENT as SITL sends them. As in 3.5, a waypoint without a hold
 * time is "fast": passed at speed, reached when the track's target gets there ({@link WaypointTrack}); the
 * landing that follows a mission's last waypoint stops the copter as BRAKE does and descends at once, and the copter
 * disarms as soon as it has landed (3.5's mission end), as in LAND mode.
 */
final class Navigator {

    private static final long SECOND_NANOS = 1_000_000_000L;
    /** A take-off or guided go-to has reached its altitude within this. */
    private static final double ALTITUDE_REACHED_M = 0.5;
    /** A mission waypoint counts as reached within WPNAV_RADIUS and this much altitude. */
    private static final double WAYPOINT_ALTITUDE_M = 1.0;
    private static final int FRAME_GLOBAL = 0;
    private static final int FRAME_GLOBAL_INT = 5;

    private enum Task {
        NONE, GUIDED_TAKEOFF, GUIDED_GOTO, MISSION_NAV, MISSION_TAKEOFF, MISSION_HOLD, MISSION_LAND_APPROACH,
        MISSION_LANDING, MISSION_LANDED, MISSION_DONE, LAND, RTL_CLIMB, RTL_RETURN, RTL_LAND
    }

    private final CopterParameters params;
    private final PositionController position;
    private final MissionServer mission;
    private final LandDetector ground;
    private final LocalFrame frame;
    private final Outbox outbox;
    private Task task = Task.NONE;
    private int lastReachedSeq = -1;
    private long holdUntilNanos;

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

    /** A mode without a task of its own (STABILIZE, LOITER, BRAKE, a GUIDED hold). */
    void idle() {
        task = Task.NONE;
    }

    void guidedTakeOff(double altM) {
        position.flyTo(position.eastM(), position.northM(), altM, false);
        task = Task.GUIDED_TAKEOFF;
    }

    void guidedGoTo(MissionItem item) {
        LocalPoint p = local(item);
        position.flyTo(p.eastM(), p.northM(), p.upM(), false);
        task = Task.GUIDED_GOTO;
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
                    double altM = Math.max(relativeAltM(item), position.upM());
                    position.flyTo(position.eastM(), position.northM(), altM, false);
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
            case MISSION_NAV -> {
                if (position.destinationReached() && position.altitudeErrorM() < WAYPOINT_ALTITUDE_M) {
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
        MissionItem item = mission.item(seq);
        boolean holds = item.command() == MavCmdId.NAV_WAYPOINT || item.command() == MavCmdId.NAV_LOITER_TIME;
        if (item.command() == MavCmdId.NAV_LOITER_UNLIM) {
            task = Task.MISSION_DONE;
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
