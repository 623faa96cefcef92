package org.collisionsim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavResult;
import io.dronefleet.mavlink.common.MissionSetCurrent;
import io.dronefleet.mavlink.common.SetMode;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavState;
import io.dronefleet.mavlink.minimal.MavType;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import org.collisionsim.clock.ManualClock;
import org.junit.jupiter.api.Test;

/**
 * A run that aborts while a drone's start sequence (speed, current waypoint, AUTO) is under way lands it: the
 * steps after the LAND order are not sent, so no AUTO undoes the LAND (found by killing a SITL process at the
 * start of the test: the other drone flew its mission on).
 */
class LandCancelsCompositesTest {

    private final ManualClock clock = new ManualClock();
    private final List<byte[]> sent = new ArrayList<>();
    private final Drone drone = new Drone(1, clock, MavControllerConfig.defaults(), sent::add, false, w -> { });
    private final MavCodec vehicle = new MavCodec(1, 1, MavCodec.Version.V2);
    private final MavCodec reader = new MavCodec(1, 1, MavCodec.Version.V2);

    private List<Object> drainSent() {
        List<Object> out = new ArrayList<>();
        for (byte[] frame : sent) {
            for (MavlinkMessage<?> m : reader.decode(frame, 0, frame.length)) {
                out.add(m.getPayload());
            }
        }
        sent.clear();
        return out;
    }

    private void ack(MavCmd command) {
        byte[] f = vehicle.encode(CommandAck.builder().command(command).result(MavResult.MAV_RESULT_ACCEPTED).build());
        drone.receive(f, 0, f.length);
    }

    private void heartbeat() {
        byte[] hb = vehicle.encode(Heartbeat.builder().type(MavType.MAV_TYPE_QUADROTOR)
                .autopilot(MavAutopilot.MAV_AUTOPILOT_ARDUPILOTMEGA).customMode(CopterMode.GUIDED.customMode())
                .systemStatus(MavState.MAV_STATE_ACTIVE).mavlinkVersion(3).build());
        drone.receive(hb, 0, hb.length);
    }

    @Test
    void aLandOrderedDuringTheStartSequenceStopsItsRemainingSteps() {
        heartbeat();
        drainSent();
        CompletableFuture<CommandResult> start = drone.action().startMission(10, 1);
        heartbeat(); // orders go out as packets arrive
        assertThat(drainSent()).anySatisfy(p -> assertThat(p).isInstanceOfSatisfying(CommandLong.class,
                c -> assertThat(c.command().entry()).isEqualTo(MavCmd.MAV_CMD_DO_CHANGE_SPEED)));

        drone.action().land();
        heartbeat();
        ack(MavCmd.MAV_CMD_DO_CHANGE_SPEED);
        heartbeat();
        heartbeat();

        assertThat(start).isCompletedWithValue(CommandResult.FAILED);
        List<Object> after = drainSent();
        assertThat(after).noneMatch(p -> p instanceof MissionSetCurrent)
                .noneMatch(p -> p instanceof CommandLong c && c.command().entry() == MavCmd.MAV_CMD_DO_SET_MISSION_CURRENT);
        // what goes out now is the LAND mode change (SET_MODE or DO_SET_MODE to LAND, custom mode 9)
        assertThat(after).anyMatch(p -> p instanceof SetMode m && m.customMode() == CopterMode.LAND.customMode()
                || p instanceof CommandLong c && c.command().entry() == MavCmd.MAV_CMD_DO_SET_MODE
                && c.param2() == CopterMode.LAND.customMode());
    }
}
