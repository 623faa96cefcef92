package org.collisionsim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.common.MavDataStream;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavType;
import io.dronefleet.mavlink.util.EnumValue;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;
import org.collisionsim.clock.ManualClock;
import org.junit.jupiter.api.Test;

/** The telemetry a drone asks for: only the streams the run reads, as ArduSim does (issue 9). */
class DroneStreamsTest {

    private final ManualClock clock = new ManualClock();
    private final List<byte[]> sent = new ArrayList<>();
    private final Drone drone = new Drone(1, clock, MavControllerConfig.defaults(), sent::add, false, w -> { });
    private final MavCodec vehicle = new MavCodec(1, 1, MavCodec.Version.V1);

    @Test
    void theFirstHeartbeatAsksForPositionStatusAndEkfStreamsOnly() {
        byte[] hb = vehicle.encode(Heartbeat.builder().type(MavType.MAV_TYPE_QUADROTOR)
                .autopilot(MavAutopilot.MAV_AUTOPILOT_ARDUPILOTMEGA).customMode(0).build());
        drone.receive(hb, 0, hb.length);

        Map<Integer, Integer> ratesByStream = sent.stream()
                .flatMap(f -> vehicle.decode(f, 0, f.length).stream())
                .map(m -> m.getPayload())
                .filter(RequestDataStream.class::isInstance).map(RequestDataStream.class::cast)
                .peek(r -> assertThat(r.startStop()).isEqualTo(1))
                .collect(Collectors.toMap(RequestDataStream::reqStreamId, RequestDataStream::reqMessageRate));
        assertThat(ratesByStream).containsOnly(
                Map.entry(id(MavDataStream.MAV_DATA_STREAM_POSITION), 10),
                Map.entry(id(MavDataStream.MAV_DATA_STREAM_EXTENDED_STATUS), 10),
                Map.entry(id(MavDataStream.MAV_DATA_STREAM_EXTRA3), 1));
    }

    private static int id(MavDataStream s) {
        return EnumValue.of(s).value();
    }
}
