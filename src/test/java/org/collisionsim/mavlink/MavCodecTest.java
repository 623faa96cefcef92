package org.collisionsim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.ardupilotmega.EkfStatusReport;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.ParamSet;
import io.dronefleet.mavlink.util.EnumValue;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class MavCodecTest {

    private static byte[] frames(boolean v2, Object... payloads) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        MavlinkConnection c = MavlinkConnection.create(new ByteArrayInputStream(new byte[0]), out);
        for (Object p : payloads) {
            if (v2) {
                c.send2(1, 1, p);
            } else {
                c.send1(1, 1, p);
            }
        }
        return out.toByteArray();
    }

    private static final Object POSITION = GlobalPositionInt.builder().lat(394800000).lon(-3498000).relativeAlt(20000)
            .build();
    private static final Object EKF = EkfStatusReport.builder().flags(EnumValue.create(895)).build();

    @Test
    void framesSplitAcrossReadsAreReassembled() throws IOException {
        for (boolean v2 : new boolean[] {false, true}) {
            byte[] bytes = frames(v2, CommandTrackerTest.heartbeat(CopterMode.GUIDED), POSITION, EKF);
            MavCodec codec = new MavCodec();
            List<Object> got = new ArrayList<>();
            for (int i = 0; i < bytes.length; i += 7) { // cut anywhere, even inside headers
                for (MavlinkMessage<?> m : codec.decode(bytes, i, Math.min(7, bytes.length - i))) {
                    got.add(m.getPayload());
                }
            }
            assertThat(got).containsExactly(CommandTrackerTest.heartbeat(CopterMode.GUIDED), POSITION, EKF);
            assertThat(codec.received()).isEqualTo(3);
            assertThat(codec.dropped()).isZero();
            assertThat(codec.peerSpeaksV2()).isEqualTo(v2);
        }
    }

    @Test
    void corruptFramesAndGarbageAreCountedAndDoNotHideTheNextFrame() throws IOException {
        byte[] good = frames(true, POSITION);
        byte[] bad = frames(true, EKF);
        bad[bad.length - 1] ^= 0x55; // CRC broken
        ByteArrayOutputStream stream = new ByteArrayOutputStream();
        stream.write(new byte[] {1, 2, 3});
        stream.write(bad);
        stream.write(good);
        byte[] all = stream.toByteArray();
        MavCodec codec = new MavCodec();
        List<MavlinkMessage<?>> got = codec.decode(all, 0, all.length);
        assertThat(got).hasSize(1);
        assertThat(got.get(0).getPayload()).isEqualTo(POSITION);
        assertThat(codec.dropped()).isEqualTo(2);
    }

    @Test
    void answersInTheVersionTheDroneSpeaks() throws IOException {
        MavCodec codec = new MavCodec();
        Object param = ParamSet.builder().paramId("BATT_CAPACITY").paramValue(5e8f).build();
        assertThat(codec.encode(param)[0] & 0xFF).isEqualTo(0xFE);
        byte[] v2 = frames(true, POSITION);
        codec.decode(v2, 0, v2.length);
        byte[] answer = codec.encode(param);
        assertThat(answer[0] & 0xFF).isEqualTo(0xFD);
        assertThat(answer[5] & 0xFF).isEqualTo(MavCodec.GCS_SYSTEM_ID);
        assertThat(answer[6] & 0xFF).isEqualTo(MavCodec.GCS_COMPONENT_ID);
        assertThat(codec.sent()).isEqualTo(2);
    }
}
