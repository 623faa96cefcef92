package org.collisionsim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import com.code_intelligence.jazzer.api.FuzzedDataProvider;
import com.code_intelligence.jazzer.junit.FuzzTest;
import io.dronefleet.mavlink.annotations.MavlinkMessageInfo;
import io.dronefleet.mavlink.ardupilotmega.ArdupilotmegaDialect;
import java.io.ByteArrayOutputStream;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.IntStream;
import org.collisionsim.clock.ManualClock;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mission.MissionItem;
import org.junit.jupiter.api.Timeout;

/**
 * The controller's MAVLink receive path under hostile bytes: {@link Drone#receive} (frame splitting, CRC,
 * unknown ids, MAVLink 1 and 2, signed and truncated frames, payloads of any content) with orders in flight, so
 * acks, mission requests and parameter values are handled too. It must never throw: on the I/O thread a
 * RuntimeException marks the drone failed (the property tested: nothing escapes {@link Drone#receive}). {@code rawBytes} takes the input as it comes (garbage, cut frames);
 * {@code validFrames} builds frames with a correct CRC around fuzzed payloads, to reach every message's decoder.
 * Corpus in src/test/resources/org/collisionsim/mavlink/MavlinkReceiveFuzzTestInputs/.
 */
@Timeout(value = 10, unit = TimeUnit.SECONDS)
class MavlinkReceiveFuzzTest {

    /** Every message id the controller's dialect knows, with its CRC_EXTRA. */
    private static final int[][] KNOWN = known();

    private final ManualClock clock = new ManualClock();

    /** A drone with an upload, a download and a command in flight, as during set-up. */
    private Drone busyDrone() {
        Drone drone = new Drone(1, clock, MavControllerConfig.defaults(), frame -> { }, false, w -> { });
        drone.mission().upload(List.of(MissionItem.waypoint(new GeoPoint(39.48, -0.35, 10))));
        drone.mission().download();
        drone.action().arm();
        drone.action().setParam("WPNAV_SPEED", 500);
        drone.tick();
        return drone;
    }

    @FuzzTest(maxDuration = "30s")
    void rawBytes(FuzzedDataProvider data) {
        Drone drone = busyDrone();
        while (data.remainingBytes() > 0) {
            byte[] chunk = data.consumeBytes(data.consumeInt(1, 300));
            drone.receive(chunk, 0, chunk.length);
            if (data.consumeBoolean()) {
                clock.advance(Duration.ofMillis(data.consumeInt(0, 3000)));
                drone.tick();
            }
        }
    }

    @FuzzTest(maxDuration = "30s")
    void validFrames(FuzzedDataProvider data) {
        Drone drone = busyDrone();
        ByteArrayOutputStream stream = new ByteArrayOutputStream();
        while (data.remainingBytes() > 4) {
            int[] message = KNOWN[data.consumeInt(0, KNOWN.length - 1)];
            stream.writeBytes(frame(data.consumeBoolean(), message[0], message[1], data.consumeInt(0, 255),
                    data.consumeBoolean() ? 1 : data.consumeInt(0, 255), data.consumeInt(0, 255),
                    data.consumeBytes(data.consumeInt(0, 255))));
        }
        byte[] all = stream.toByteArray();
        drone.receive(all, 0, all.length);
        clock.advance(Duration.ofSeconds(1));
        drone.tick();
        // frames may hold frames (a fuzzed payload), so the counts have no tighter bound than this
        assertThat(drone.framesReceived()).isLessThanOrEqualTo(all.length / 8);
    }

    /** A MAVLink 1 or 2 frame with a correct checksum (X.25 over header and payload, then CRC_EXTRA). */
    static byte[] frame(boolean v2, int id, int crcExtra, int seq, int sys, int comp, byte[] payload) {
        if (!v2 && id > 255) {
            v2 = true; // MAVLink 1 has 8-bit ids
        }
        ByteArrayOutputStream f = new ByteArrayOutputStream();
        f.write(v2 ? 0xFD : 0xFE);
        f.write(payload.length);
        if (v2) {
            f.write(0); // incompat flags: unsigned
            f.write(0);
        }
        f.write(seq);
        f.write(sys);
        f.write(comp);
        f.write(id & 0xFF);
        if (v2) {
            f.write((id >> 8) & 0xFF);
            f.write((id >> 16) & 0xFF);
        }
        f.writeBytes(payload);
        byte[] body = f.toByteArray();
        int crc = 0xFFFF;
        for (int i = 1; i < body.length; i++) {
            crc = x25(crc, body[i]);
        }
        crc = x25(crc, (byte) crcExtra);
        f.write(crc & 0xFF);
        f.write(crc >> 8);
        return f.toByteArray();
    }

    private static int x25(int crc, byte b) {
        int tmp = (b ^ crc) & 0xFF;
        tmp = (tmp ^ (tmp << 4)) & 0xFF;
        return ((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4)) & 0xFFFF;
    }

    private static int[][] known() {
        ArdupilotmegaDialect dialect = new ArdupilotmegaDialect();
        return IntStream.range(0, 1 << 16).filter(dialect::supports)
                .mapToObj(id -> new int[] {id, ((Class<?>) dialect.resolve(id)).getAnnotation(MavlinkMessageInfo.class).crc()})
                .toArray(int[][]::new);
    }
}
