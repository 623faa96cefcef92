package org.collisionsim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.common.GlobalPositionInt;
import java.time.Duration;
import org.collisionsim.clock.ManualClock;
import org.junit.jupiter.api.Test;

/** Telemetry decoding in {@link Drone}, fed frames directly (no socket). */
class DronePositionTest {

    private final ManualClock clock = new ManualClock();
    private final Drone drone = new Drone(1, clock, MavControllerConfig.defaults(), frame -> { }, false, w -> { });
    private final MavCodec vehicle = new MavCodec(1, 1, MavCodec.Version.V1);

    private void receive(Object payload) {
        byte[] frame = vehicle.encode(payload);
        drone.receive(frame, 0, frame.length);
    }

    @Test
    void latitudeAndLongitudeZeroIsNoPositionYet() {
        // real SITL sends these for its first seconds, before its GPS has a position
        receive(GlobalPositionInt.builder().timeBootMs(1_000).lat(0).lon(0).alt(0).relativeAlt(0).build());
        assertThat(drone.state().hasPosition()).isFalse();

        clock.advance(Duration.ofSeconds(2));
        receive(GlobalPositionInt.builder().timeBootMs(3_000).lat(394800229).lon(-3498329).alt(0).relativeAlt(0)
                .build());
        assertThat(drone.state().hasPosition()).isTrue();
        assertThat(drone.state().position().latDeg()).isEqualTo(39.4800229);
    }

    @Test
    void measuresTheVehicleClockAgainstTheSimulationClock() {
        receive(GlobalPositionInt.builder().timeBootMs(10_000).lat(1).lon(1).build());
        clock.advance(Duration.ofSeconds(20));
        receive(GlobalPositionInt.builder().timeBootMs(20_000).lat(1).lon(1).build());
        assertThat(drone.telemetry().vehicleClockRate()).isEqualTo(0.5);
    }

    @Test
    void theVerticalSpeedIsTheAltitudesRateWhateverSignVzHas() {
        // 3.5.7 sends vz positive up (docs/orders-notes.md): the climb is read from the altitude instead
        receive(GlobalPositionInt.builder().timeBootMs(1_000).lat(1).lon(1).relativeAlt(10_000).vz((short) 250)
                .build());
        receive(GlobalPositionInt.builder().timeBootMs(1_200).lat(1).lon(1).relativeAlt(10_500).vz((short) 250)
                .build());
        assertThat(drone.state().velocityDownMps()).isEqualTo(-2.5);
        receive(GlobalPositionInt.builder().timeBootMs(1_400).lat(1).lon(1).relativeAlt(10_300).vz((short) 250)
                .build());
        assertThat(drone.state().velocityDownMps()).isEqualTo(1.0);
    }

    @Test
    void aWaypointIsReachedWhenAutoMovesOnEvenIfItsReportWasLost() {
        java.util.List<Integer> reached = new java.util.ArrayList<>();
        drone.telemetry().addListener(new DroneListener() {
            @Override
            public void onWaypointReached(int seq) {
                reached.add(seq);
            }
        });
        receive(io.dronefleet.mavlink.minimal.Heartbeat.builder()
                .autopilot(io.dronefleet.mavlink.minimal.MavAutopilot.MAV_AUTOPILOT_ARDUPILOTMEGA)
                .customMode(CopterMode.AUTO.customMode()).build());
        receive(io.dronefleet.mavlink.common.MissionCurrent.builder().seq(1).build());
        receive(io.dronefleet.mavlink.common.MissionItemReached.builder().seq(1).build());
        receive(io.dronefleet.mavlink.common.MissionCurrent.builder().seq(2).build());
        // item 2's MISSION_ITEM_REACHED is lost
        receive(io.dronefleet.mavlink.common.MissionCurrent.builder().seq(3).build());
        assertThat(reached).containsExactly(1, 2);
        assertThat(drone.state().lastReachedWaypoint()).isEqualTo(2);
        // a jump the controller ordered is no arrival
        drone.telemetry().currentOrdered(4);
        receive(io.dronefleet.mavlink.common.MissionCurrent.builder().seq(4).build());
        assertThat(reached).containsExactly(1, 2);
    }
}
