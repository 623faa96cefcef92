package org.collisionsim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.Mavlink2Message;
import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.ardupilotmega.EkfStatusReport;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.ParamSet;
import io.dronefleet.mavlink.util.EnumValue;
import java.io.ByteArrayOutputStream;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class MavCodecTest {

    private static final Object HEARTBEAT = CommandTrackerTest.heartbeat(CopterMode.GUIDED);
    private static final Object POSITION = GlobalPositionInt.builder().lat(394800000).lon(-3498000).relativeAlt(20000)
            .build();
    private static final Object EKF = EkfStatusReport.builder().flags(EnumValue.create(895)).build();
    private static final Object PARAM = ParamSet.builder().paramId("BATT_CAPACITY").paramValue(5e8f).build();

    /** The frames a drone (system 1, component 1) sends, in the given version. */
    private static byte[] frames(MavCodec.Version version, Object... payloads) {
        MavCodec drone = new MavCodec(1, 1, version);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (Object p : payloads) {
            out.writeBytes(drone.encode(p));
        }
        return out.toByteArray();
    }

    private static byte[] concat(byte[]... parts) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (byte[] p : parts) {
            out.writeBytes(p);
        }
        return out.toByteArray();
    }

    private static MavCodec gcs() {
        return new MavCodec(MavCodec.GCS_SYSTEM_ID, MavCodec.GCS_COMPONENT_ID, MavCodec.Version.V1);
    }

    private static List<Object> payloads(List<MavlinkMessage<?>> messages) {
        return messages.stream().map(m -> (Object) m.getPayload()).toList();
    }

    @Test
    void roundTripsInBothVersionsWithTheSendersIdsAndItsOwnSequence() {
        for (MavCodec.Version version : MavCodec.Version.values()) {
            MavCodec sender = new MavCodec(7, 42, version);
            MavCodec receiver = gcs();
            List<MavlinkMessage<?>> got = new ArrayList<>();
            for (Object p : new Object[] {HEARTBEAT, POSITION, EKF}) {
                byte[] frame = sender.encode(p);
                assertThat(frame[0] & 0xFF).isEqualTo(version == MavCodec.Version.V2 ? 0xFD : 0xFE);
                got.addAll(receiver.decode(frame, 0, frame.length));
            }
            assertThat(payloads(got)).containsExactly(HEARTBEAT, POSITION, EKF);
            assertThat(got).allSatisfy(m -> {
                assertThat(m.getOriginSystemId()).isEqualTo(7);
                assertThat(m.getOriginComponentId()).isEqualTo(42);
                assertThat(m instanceof Mavlink2Message).isEqualTo(version == MavCodec.Version.V2);
            });
            assertThat(got).extracting(MavlinkMessage::getSequence).containsExactly(0, 1, 2);
            assertThat(sender.sent()).isEqualTo(3);
            assertThat(receiver.received()).isEqualTo(3);
            assertThat(receiver.dropped()).isZero();
        }
    }

    @Test
    void framesCutAtEveryByteOffsetAreReassembled() {
        for (MavCodec.Version version : MavCodec.Version.values()) {
            byte[] bytes = frames(version, HEARTBEAT, POSITION, EKF);
            for (int cut = 0; cut <= bytes.length; cut++) {
                MavCodec codec = gcs();
                List<MavlinkMessage<?>> got = new ArrayList<>(codec.decode(bytes, 0, cut));
                got.addAll(codec.decode(bytes, cut, bytes.length - cut));
                assertThat(payloads(got)).as("%s cut at %d", version, cut).containsExactly(HEARTBEAT, POSITION, EKF);
                assertThat(codec.dropped()).isZero();
            }
            MavCodec byteByByte = gcs();
            List<MavlinkMessage<?>> got = new ArrayList<>();
            for (int i = 0; i < bytes.length; i++) {
                got.addAll(byteByByte.decode(bytes, i, 1));
            }
            assertThat(payloads(got)).containsExactly(HEARTBEAT, POSITION, EKF);
        }
    }

    @Test
    void garbageBetweenFramesIsSkippedAndCountedOncePerRun() {
        byte[] position = frames(MavCodec.Version.V2, POSITION);
        byte[] ekf = frames(MavCodec.Version.V1, EKF);
        byte[] all = concat(new byte[] {1, 2, 3}, position, new byte[] {4, 5}, ekf);
        MavCodec codec = gcs();
        List<MavlinkMessage<?>> got = new ArrayList<>(codec.decode(all, 0, 4)); // a run across two reads
        got.addAll(codec.decode(all, 4, all.length - 4));
        assertThat(payloads(got)).containsExactly(POSITION, EKF);
        assertThat(codec.dropped()).isEqualTo(2);
    }

    @Test
    void badCrcIsCountedAndDoesNotHideTheNextFrame() {
        byte[] bad = frames(MavCodec.Version.V2, EKF);
        bad[bad.length - 1] ^= 0x55;
        byte[] all = concat(new byte[] {1, 2, 3}, bad, frames(MavCodec.Version.V2, POSITION));
        MavCodec codec = gcs();
        assertThat(payloads(codec.decode(all, 0, all.length))).containsExactly(POSITION);
        assertThat(codec.dropped()).isEqualTo(2); // the garbage run and the bad frame
        assertThat(codec.received()).isEqualTo(1);
    }

    @Test
    void aCorruptLengthIsRescannedSoTheFrameItSwallowsStillArrives() {
        byte[] stream = frames(MavCodec.Version.V1, HEARTBEAT, POSITION, EKF);
        stream[1] = (byte) 200; // the heartbeat claims to run far into the next frames
        byte[] all = concat(stream, new byte[200]);
        MavCodec codec = gcs();
        assertThat(payloads(codec.decode(all, 0, all.length))).containsExactly(POSITION, EKF);
        assertThat(codec.dropped()).isEqualTo(2); // the bad frame and the trailing zeros
    }

    @Test
    void unknownMessageIdIsCounted() {
        // a MAVLink 2 frame of message 0xABCDEF, which no dialect defines
        byte[] unknown = {(byte) 0xFD, 2, 0, 0, 0, 1, 1, (byte) 0xEF, (byte) 0xCD, (byte) 0xAB, 9, 9, 0x12, 0x34};
        byte[] all = concat(unknown, frames(MavCodec.Version.V2, HEARTBEAT));
        MavCodec codec = gcs();
        assertThat(payloads(codec.decode(all, 0, all.length))).containsExactly(HEARTBEAT);
        assertThat(codec.dropped()).isEqualTo(1);
    }

    @Test
    void answersInTheVersionThePeerLastSpoke() {
        MavCodec codec = gcs();
        assertThat(codec.encode(PARAM)[0] & 0xFF).isEqualTo(0xFE);
        byte[] v2 = frames(MavCodec.Version.V2, POSITION);
        codec.decode(v2, 0, v2.length);
        byte[] answer = codec.encode(PARAM);
        assertThat(answer[0] & 0xFF).isEqualTo(0xFD);
        assertThat(answer[5] & 0xFF).isEqualTo(MavCodec.GCS_SYSTEM_ID);
        assertThat(answer[6] & 0xFF).isEqualTo(MavCodec.GCS_COMPONENT_ID);
        byte[] v1 = frames(MavCodec.Version.V1, POSITION);
        codec.decode(v1, 0, v1.length);
        assertThat(codec.encode(PARAM)[0] & 0xFF).isEqualTo(0xFE);
    }

    @Test
    void framesOfMessagesNotReadAreCountedNotDecodedAndABadChecksumIsStillRejected() {
        for (MavCodec.Version version : MavCodec.Version.values()) {
            MavCodec reader = new MavCodec(MavCodec.GCS_SYSTEM_ID, MavCodec.GCS_COMPONENT_ID, MavCodec.Version.V1,
                    MavCodec.ids(java.util.Set.of(HEARTBEAT.getClass(), POSITION.getClass())));
            byte[] ekf = frames(version, EKF);
            byte[] corrupt = ekf.clone();
            corrupt[corrupt.length - 3] ^= 0x40; // a payload byte: the checksum no longer matches

            List<MavlinkMessage<?>> got = reader.decode(concat(frames(version, HEARTBEAT), ekf, corrupt,
                    frames(version, POSITION)), 0, ekf.length * 2 + frames(version, HEARTBEAT, POSITION).length);

            assertThat(payloads(got)).as(version.name()).containsExactly(HEARTBEAT, POSITION);
            assertThat(reader.received()).as(version.name()).isEqualTo(3);
            assertThat(reader.dropped()).as(version.name()).isEqualTo(1);
        }
    }
}
