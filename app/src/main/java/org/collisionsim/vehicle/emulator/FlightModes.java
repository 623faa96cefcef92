package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.MavResult;
import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.SetMode;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.util.EnumValue;
import org.collisionsim.mission.MissionItem;

/**
 * The flight mode and the arming state, and the commands that change them (ArduCopter's set_mode, each mode's
 * init, AP_Arming and the COMMAND_LONGs of GCS_MAVLink), with 3.5's answers: SET_MODE is acknowledged as a
 * COMMAND_ACK for message 11, DO_SET_MODE is UNSUPPORTED before 4.x, arming needs a 3D fix and an armable mode.
 * Entering a mode sets up the navigator and the position controller; the navigator then flies it. Guided go-tos
 * and velocities are flown only in GUIDED.
 */
final class FlightModes implements MissionServer.Autopilot, PositionTargets.Guided {

    /** SET_MODE's message id, which 3.5 puts in the COMMAND_ACK it answers SET_MODE with. */
    private static final int SET_MODE_MSG_ID = 11;
    /** COMPONENT_ARM_DISARM param2 that disarms even in flight. */
    private static final int FORCE_DISARM_MAGIC = 21196;

    private final EmulatorOptions options;
    private final EkfWarmUp ekf;
    private final CopterParameters params;
    private final PositionController position;
    private final Navigator navigator;
    private final MissionServer mission;
    private final LandDetector ground;
    private final RcThrottle throttle;
    private final Outbox outbox;
    private FlightMode mode = FlightMode.STABILIZE;
    private boolean armed;

    FlightModes(EmulatorOptions options, EkfWarmUp ekf, CopterParameters params, PositionController position,
                Navigator navigator, MissionServer mission, LandDetector ground, RcThrottle throttle, Outbox outbox) {
        this.options = options;
        this.ekf = ekf;
        this.params = params;
        this.position = position;
        this.navigator = navigator;
        this.mission = mission;
        this.ground = ground;
        this.throttle = throttle;
        this.outbox = outbox;
    }

    FlightMode mode() {
        return mode;
    }

    boolean armed() {
        return armed;
    }

    /** SET_MODE: acknowledged, as 3.5 does, by a COMMAND_ACK carrying SET_MODE's message id. */
    void onSetMode(SetMode m, long nowNanos) {
        boolean ok = (m.baseMode().value() & FlightMode.CUSTOM_MODE_ENABLED) != 0
                && setMode(m.customMode(), nowNanos);
        outbox.send(CommandAck.builder().command(EnumValue.create(SET_MODE_MSG_ID))
                .result(ok ? MavResult.MAV_RESULT_ACCEPTED : MavResult.MAV_RESULT_FAILED).build());
    }

    void onCommand(CommandLong c, long nowNanos) {
        MavResult result = switch (c.command().value()) {
            case MavCmdId.COMPONENT_ARM_DISARM -> armDisarm(c.param1(), c.param2(), nowNanos);
            case MavCmdId.NAV_TAKEOFF -> takeOff(c.param7());
            case MavCmdId.DO_SET_MODE -> options.supportsDoSetMode()
                    ? accepted((((int) c.param1()) & FlightMode.CUSTOM_MODE_ENABLED) != 0
                            && setMode((long) c.param2(), nowNanos))
                    : MavResult.MAV_RESULT_UNSUPPORTED;
            case MavCmdId.DO_CHANGE_SPEED -> {
                params.setMissionSpeed(c.param2());
                yield accepted(c.param2() > 0);
            }
            case MavCmdId.NAV_LAND -> accepted(setMode(FlightMode.LAND.customMode(), nowNanos));
            case MavCmdId.NAV_RETURN_TO_LAUNCH -> accepted(setMode(FlightMode.RTL.customMode(), nowNanos));
            case MavCmdId.MISSION_START -> accepted(armed && setMode(FlightMode.AUTO.customMode(), nowNanos));
            default -> MavResult.MAV_RESULT_UNSUPPORTED;
        };
        outbox.send(CommandAck.builder().command(c.command()).result(result).build());
    }

    @Override
    public boolean goTo(MissionItem item) {
        if (mode != FlightMode.GUIDED) {
            return false;
        }
        navigator.guidedGoTo(item);
        return true;
    }

    @Override
    public void flyTo(LocalPoint p) {
        if (mode == FlightMode.GUIDED) {
            navigator.guidedGoTo(p);
        }
    }

    @Override
    public void flyVelocity(double eastMps, double northMps, double upMps, long nowNanos) {
        if (mode == FlightMode.GUIDED) {
            navigator.guidedVelocity(eastMps, northMps, upMps, nowNanos);
        }
    }

    /**
     * In AUTO, the mission restarts at once at the item (even the current one): a 3-D leg to it from where the
     * copter is headed; once the mission has ended, as in GUIDED or any other mode, only the current item changes
     * (SITL 3.5.7, docs/orders-notes.md).
     */
    @Override
    public boolean restartAt(int seq, long nowNanos) {
        if (mode != FlightMode.AUTO || navigator.missionEnded()) {
            return false;
        }
        navigator.startMission(Math.max(1, seq), nowNanos);
        return true;
    }

    /**
     * One physics step of an armed copter on the ground: lifts off when asked to climb, else disarms when the land
     * detector says so. Returns whether the copter is in the air.
     */
    boolean stepOnGround(long nowNanos) {
        boolean disarmWhenLanded = mode == FlightMode.LAND || navigator.disarmsOnLanding();
        LandDetector.OnGround next = ground.step(nowNanos, position.wantsLiftOff(throttle.climbRateMps(nowNanos)),
                throttle.low(nowNanos), disarmWhenLanded, params.disarmDelayNanos());
        if (next == LandDetector.OnGround.DISARMS) {
            disarm();
        }
        return next == LandDetector.OnGround.LIFTS_OFF;
    }

    private static MavResult accepted(boolean ok) {
        return ok ? MavResult.MAV_RESULT_ACCEPTED : MavResult.MAV_RESULT_FAILED;
    }

    /**
     * Enters a mode as its init() does; false (and the mode unchanged) when it cannot be entered. A LOITER or BRAKE
     * stop under way also ends when an unknown or unsupported mode is refused: the emulator has always done so
     * (ArduCopter would keep stopping), and the split into roles changes no behaviour.
     */
    private boolean setMode(long customMode, long nowNanos) {
        FlightMode m = FlightMode.of(customMode).orElse(null);
        if (m != null && m == mode) {
            return true; // 3.5's set_mode returns at once for the mode it is in: nothing is entered again
        }
        if (m != null && m.needsPosition() && !ekf.ready(nowNanos)) {
            return false;
        }
        position.clearStop();
        if (m == null) {
            return false;
        }
        double decel = params.stopDecelMps2();
        switch (m) {
            case STABILIZE, ALT_HOLD -> {
                navigator.idle();
                position.releaseHorizontal(decel);
                position.climbByPilot();
            }
            case LOITER, POSHOLD -> {
                navigator.idle();
                position.startStop(StopController.LOITER, nowNanos);
                position.climbByPilot();
            }
            case BRAKE -> {
                navigator.idle();
                position.startStop(StopController.BRAKE, nowNanos);
                position.holdAltitude(position.upM());
            }
            case GUIDED -> {
                navigator.idle();
                position.holdStoppingPoint(decel);
                position.holdAltitude(position.upM());
            }
            case AUTO -> {
                if (mission.size() <= 1) {
                    return false;
                }
                mode = m;
                navigator.startMission(Math.max(1, mission.currentSeq()), nowNanos);
                return true;
            }
            case LAND -> navigator.land(nowNanos);
            case RTL -> navigator.returnToLaunch();
            default -> {
                return false;
            }
        }
        mode = m;
        return true;
    }

    private MavResult armDisarm(float param1, float param2, long nowNanos) {
        if (param1 == 1) {
            if (armed) {
                return MavResult.MAV_RESULT_ACCEPTED;
            }
            if (!ekf.ready(nowNanos)) {
                statusText("PreArm: Need 3D Fix");
                return MavResult.MAV_RESULT_FAILED;
            }
            if (!mode.armable()) {
                statusText("Arm: Mode not armable");
                return MavResult.MAV_RESULT_FAILED;
            }
            armed = true;
            ground.armed(nowNanos);
            return MavResult.MAV_RESULT_ACCEPTED;
        }
        if (param1 == 0 && (!armed || ground.onGround() || param2 == FORCE_DISARM_MAGIC)) {
            disarm();
            return MavResult.MAV_RESULT_ACCEPTED;
        }
        return MavResult.MAV_RESULT_UNSUPPORTED;
    }

    private MavResult takeOff(float altM) {
        if (mode != FlightMode.GUIDED || !armed || !ground.onGround() || !(altM > 0)) {
            return MavResult.MAV_RESULT_FAILED;
        }
        navigator.guidedTakeOff(altM);
        return MavResult.MAV_RESULT_ACCEPTED;
    }

    private void disarm() {
        armed = false;
        position.stopMoving();
    }

    private void statusText(String text) {
        outbox.send(Statustext.builder().severity(MavSeverity.MAV_SEVERITY_CRITICAL).text(text).build());
    }
}
