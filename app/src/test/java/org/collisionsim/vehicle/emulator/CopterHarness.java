package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavFrame;
import io.dronefleet.mavlink.common.MavResult;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionItem;
import io.dronefleet.mavlink.common.MissionSetCurrent;
import io.dronefleet.mavlink.common.ParamSet;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.common.SetMode;
import io.dronefleet.mavlink.common.SetPositionTargetLocalNed;
import io.dronefleet.mavlink.util.EnumValue;
import java.util.ArrayList;
import java.util.List;
import java.util.function.BooleanSupplier;
import org.collisionsim.clock.ManualClock;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mavlink.CopterMode;
import org.collisionsim.mavlink.DroneState;

/** Drives one {@link EmulatedCopter} on a {@link ManualClock} the way a ground controller would. */
final class CopterHarness {

    static final GeoPoint HOME = new GeoPoint(39.48002291664762, -0.349832986208919, 10);

    /** SET_POSITION_TARGET type_mask "use vx, vy, vz only" (0x0DC7). */
    static final int VELOCITY_ONLY = 0x0DC7;

    final ManualClock clock = new ManualClock();
    final EmulatedCopter copter;
    /** Metres east and north of this copter's home. */
    final LocalFrame frame;
    /** Everything the copter sent, oldest first. */
    final List<Object> received = new ArrayList<>();

    CopterHarness() {
        this(EmulatorOptions.arduCopter357());
    }

    CopterHarness(EmulatorOptions options) {
        this(HOME, options);
    }

    CopterHarness(GeoPoint home, EmulatorOptions options) {
        this(home, options, WindGusts.calm());
    }

    CopterHarness(GeoPoint home, EmulatorOptions options, WindGusts wind) {
        copter = new EmulatedCopter(home, 90, options, clock.nanos(), wind);
        frame = LocalFrame.around(home);
        received.addAll(copter.drainOutgoing());
    }

    /** Sends a payload and returns what the copter answered at once. */
    List<Object> send(Object payload) {
        copter.handle(payload, clock.nanos());
        List<Object> out = copter.drainOutgoing();
        received.addAll(out);
        return out;
    }

    void advanceSeconds(double s) {
        long end = clock.nanos() + (long) (s * 1e9);
        while (clock.nanos() < end) {
            clock.set(Math.min(end, clock.nanos() + 50_000_000L));
            copter.advanceTo(clock.nanos());
            received.addAll(copter.drainOutgoing());
        }
    }

    /** Advances in 50 ms steps until the condition holds; returns the simulated seconds it took, or -1. */
    double advanceUntil(BooleanSupplier condition, double maxSeconds) {
        long start = clock.nanos();
        while (!condition.getAsBoolean()) {
            if (clock.nanos() - start > maxSeconds * 1e9) {
                return -1;
            }
            advanceSeconds(0.05);
        }
        return (clock.nanos() - start) / 1e9;
    }

    DroneState state() {
        return copter.snapshot();
    }

    double northM() {
        return frame.northM(state().position().latDeg());
    }

    double eastM() {
        return frame.eastM(state().position().lonDeg());
    }

    double climbMps() {
        return -state().velocityDownMps();
    }

    /** A point north and east of home, its altitude above home (as the relative-frame mission items take it). */
    GeoPoint at(double northM, double eastM, double altM) {
        return frame.toGeo(eastM, northM, 0).withAltM(altM);
    }

    /** SET_POSITION_TARGET_LOCAL_NED with a velocity only (north-east-down in the local frames); the answer. */
    List<Object> velocity(MavFrame f, double vx, double vy, double vz) {
        return send(SetPositionTargetLocalNed.builder().targetSystem(1).targetComponent(1)
                .coordinateFrame(EnumValue.of(f)).typeMask(EnumValue.create(VELOCITY_ONLY)).vx((float) vx)
                .vy((float) vy).vz((float) vz).build());
    }

    <T> List<T> receivedOf(Class<T> type) {
        return received.stream().filter(type::isInstance).map(type::cast).toList();
    }

    static <T> List<T> of(List<Object> msgs, Class<T> type) {
        return msgs.stream().filter(type::isInstance).map(type::cast).toList();
    }

    MavResult command(MavCmd cmd, float p1, float p2, float p7) {
        List<CommandAck> acks = of(send(CommandLong.builder().targetSystem(1).targetComponent(1).command(cmd)
                .param1(p1).param2(p2).param7(p7).build()), CommandAck.class);
        if (acks.size() != 1) {
            throw new AssertionError("expected one COMMAND_ACK, got " + acks);
        }
        return acks.get(0).result().entry();
    }

    void setMode(CopterMode mode) {
        send(SetMode.builder().targetSystem(1).baseMode(EnumValue.create(1)).customMode(mode.customMode()).build());
    }

    void requestStreams(int hz) {
        send(RequestDataStream.builder().targetSystem(1).targetComponent(1).reqStreamId(0).reqMessageRate(hz)
                .startStop(1).build());
    }

    void setParam(String name, float value) {
        send(ParamSet.builder().targetSystem(1).targetComponent(1).paramId(name).paramValue(value).build());
    }

    /** Boots past the GPS warm-up, GUIDED, arms and takes off to the given altitude (returns at 95 %). */
    void readyAndTakeOff(double altM) {
        advanceSeconds(36);
        setMode(CopterMode.GUIDED);
        if (command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 1, 0, 0) != MavResult.MAV_RESULT_ACCEPTED
                || command(MavCmd.MAV_CMD_NAV_TAKEOFF, 0, 0, (float) altM) != MavResult.MAV_RESULT_ACCEPTED) {
            throw new AssertionError("take-off refused");
        }
        if (advanceUntil(() -> state().relativeAltM() >= 0.95 * altM, 60) < 0) {
            throw new AssertionError("never reached take-off altitude");
        }
    }

    static MissionItem item(int seq, MavCmd cmd, double lat, double lon, double alt, float p1, float p2) {
        return MissionItem.builder().targetSystem(1).targetComponent(1).seq(seq)
                .frame(seq == 0 ? MavFrame.MAV_FRAME_GLOBAL : MavFrame.MAV_FRAME_GLOBAL_RELATIVE_ALT).command(cmd)
                .current(0).autocontinue(1).param1(p1).param2(p2).x((float) lat).y((float) lon).z((float) alt)
                .build();
    }

    static MissionItem waypoint(int seq, GeoPoint p) {
        return item(seq, MavCmd.MAV_CMD_NAV_WAYPOINT, p.latDeg(), p.lonDeg(), p.altM(), 0, 0);
    }

    /** Uploads items (seq 0 = home first) answering each MISSION_REQUEST; returns the final answer. */
    List<Object> upload(List<MissionItem> items) {
        List<Object> answer = send(MissionCount.builder().targetSystem(1).targetComponent(1).count(items.size())
                .build());
        for (MissionItem it : items) {
            answer = send(it);
        }
        return answer;
    }

    void setCurrent(int seq) {
        send(MissionSetCurrent.builder().targetSystem(1).targetComponent(1).seq(seq).build());
    }
}
