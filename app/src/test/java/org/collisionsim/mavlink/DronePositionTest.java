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
}
