package org.collisionsim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.MavlinkDialect;
import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.ardupilotmega.ArdupilotmegaDialect;
import io.dronefleet.mavlink.common.CommonDialect;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.minimal.MinimalDialect;
import io.dronefleet.mavlink.serialization.payload.reflection.ReflectionPayloadDeserializer;
import io.dronefleet.mavlink.serialization.payload.reflection.ReflectionPayloadSerializer;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.io.OutputStream;
import java.util.LinkedHashSet;
import java.util.Set;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/** The cached codec must give exactly what dronefleet's reflection codec gives, on every message type we may meet. */
class CachedPayloadCodecTest {

    private static final ReflectionPayloadSerializer REFERENCE_OUT = new ReflectionPayloadSerializer();
    private static final ReflectionPayloadDeserializer REFERENCE_IN = new ReflectionPayloadDeserializer();

    private static Set<Class<?>> messageTypes() {
        Set<Class<?>> types = new LinkedHashSet<>();
        for (MavlinkDialect d : new MavlinkDialect[] {new MinimalDialect(), new CommonDialect(),
                new ArdupilotmegaDialect()}) {
            for (Class<?> c : d.messageTypes()) {
                types.add(c);
            }
        }
        return types;
    }

    @Test
    void sameMessagesAndBytesAsDronefleetOnRandomPayloads() {
        CachedPayloadCodec codec = CachedPayloadCodec.instance();
        SplittableRandom rng = new SplittableRandom(7);
        Set<Class<?>> types = messageTypes();
        assertThat(types).hasSizeGreaterThan(150);
        for (Class<?> type : types) {
            int full = REFERENCE_OUT.serialize(REFERENCE_IN.deserialize(new byte[0], type)).length;
            for (int round = 0; round < 20; round++) {
                // full payloads, and MAVLink 2 truncated ones
                byte[] payload = new byte[round % 4 == 0 ? rng.nextInt(full + 1) : full];
                for (int i = 0; i < payload.length; i++) {
                    payload[i] = (byte) rng.nextInt(256);
                }
                Object expected = REFERENCE_IN.deserialize(payload.clone(), type);
                Object actual = codec.deserialize(payload.clone(), type);
                assertThat(actual).as(type.getSimpleName()).isEqualTo(expected);
                assertThat(codec.serialize(expected)).as(type.getSimpleName())
                        .isEqualTo(REFERENCE_OUT.serialize(expected));
            }
        }
    }

    @Test
    void installedConnectionRoundTripsAFrame() throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        MavlinkConnection sender = CachedPayloadCodec.install(MavlinkConnection.create(InputStream.nullInputStream(),
                out));
        GlobalPositionInt sent = GlobalPositionInt.builder().lat(394800229).lon(-3498329).relativeAlt(-1500)
                .hdg(35999).build();
        sender.send2(1, 1, sent);
        MavlinkConnection receiver = CachedPayloadCodec.install(MavlinkConnection.create(
                new ByteArrayInputStream(out.toByteArray()), OutputStream.nullOutputStream()));
        MavlinkMessage<?> m = receiver.next();
        assertThat(m.getPayload()).isEqualTo(sent);
    }
}
