package org.collisionsim.protocol.thesis;

import org.junit.jupiter.api.Test;

import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

class BeaconCodecTest {

    private static Beacon beacon(int points) {
        List<Beacon.BeaconPoint> list = new ArrayList<>();
        for (int i = 0; i < points; i++) {
            list.add(new Beacon.BeaconPoint(725_000.25f + i, 4_373_000.5f - 2.5f * i, 20.125f + i / 10f));
        }
        return new Beacon((short) 7, (short) 3, 123_456_789, ProtocolState.MOVING_ASIDE, (short) 2, 9.87f,
                987_654_321_012L, list);
    }

    @Test
    void roundTripsEveryField() {
        for (int n : new int[] {0, 1, 50, Beacon.MAX_POINTS}) {
            Beacon b = beacon(n);
            byte[] bytes = BeaconCodec.encode(b);
            assertThat(bytes).hasSize(BeaconCodec.HEADER_BYTES + 12 * n);
            assertThat(BeaconCodec.decode(ByteBuffer.wrap(bytes))).contains(b);
        }
    }

    @Test
    void roundTripsDoublesWithinFloatPrecision() {
        // A UTM northing near 4.4e6 m survives as a float to within half a metre (SPEC §8).
        double northing = 4_373_123.37;
        Beacon b = new Beacon((short) 1, (short) 0, 1, ProtocolState.NORMAL, (short) -1, 10f, 0,
                List.of(new Beacon.BeaconPoint(725_431.91f, (float) northing, 5f)));
        Beacon back = BeaconCodec.decode(ByteBuffer.wrap(BeaconCodec.encode(b))).orElseThrow();
        assertThat((double) back.points().get(0).y()).isCloseTo(northing, org.assertj.core.api.Assertions.within(0.5));
        assertThat(back.avoidingId()).isEqualTo((short) -1);
    }

    @Test
    void wireLayoutIsBigEndianAsInTheThesis() {
        ByteBuffer w = ByteBuffer.wrap(BeaconCodec.encode(beacon(1)));
        assertThat(w.getShort()).isEqualTo((short) 7);
        assertThat(w.getShort()).isEqualTo((short) 3);
        assertThat(w.getInt()).isEqualTo(123_456_789);
        assertThat(w.getShort()).isEqualTo(ProtocolState.MOVING_ASIDE.code());
        assertThat(w.getShort()).isEqualTo((short) 2);
        assertThat(w.getFloat()).isEqualTo(9.87f);
        assertThat(w.getLong()).isEqualTo(987_654_321_012L);
        assertThat(w.getInt()).isEqualTo(1);
        assertThat(w.getFloat()).isEqualTo(725_000.25f);
        assertThat(w.getFloat()).isEqualTo(4_373_000.5f);
        assertThat(w.getFloat()).isEqualTo(20.125f);
        assertThat(w.hasRemaining()).isFalse();
    }

    @Test
    void encodesIntoAReusableBuffer() {
        ByteBuffer out = ByteBuffer.allocateDirect(BeaconCodec.MAX_BYTES);
        BeaconCodec.encode(beacon(50), out);
        BeaconCodec.encode(beacon(2), out);
        assertThat(out.remaining()).isEqualTo(BeaconCodec.HEADER_BYTES + 24);
        assertThat(BeaconCodec.decode(out)).contains(beacon(2));
        assertThat(out.position()).as("decode leaves the buffer as it was").isZero();
    }

    @Test
    void decodesFromTheBufferPositionOn() {
        byte[] bytes = BeaconCodec.encode(beacon(3));
        ByteBuffer framed = ByteBuffer.allocate(bytes.length + 5);
        framed.position(5);
        framed.put(bytes).position(5);
        assertThat(BeaconCodec.decode(framed)).contains(beacon(3));
    }

    @Test
    void rejectsEmptyAndShortDatagrams() {
        assertThat(BeaconCodec.decode(ByteBuffer.allocate(0))).isEmpty();
        byte[] header = BeaconCodec.encode(beacon(0));
        assertThat(BeaconCodec.decode(ByteBuffer.wrap(header, 0, BeaconCodec.HEADER_BYTES - 1))).isEmpty();
    }

    @Test
    void rejectsTruncatedPoints() {
        byte[] bytes = BeaconCodec.encode(beacon(10));
        for (int cut : new int[] {1, 4, 12, 13}) {
            assertThat(BeaconCodec.decode(ByteBuffer.wrap(bytes, 0, bytes.length - cut))).as("cut %d", cut).isEmpty();
        }
    }

    @Test
    void rejectsTrailingBytes() {
        byte[] bytes = BeaconCodec.encode(beacon(2));
        ByteBuffer longer = ByteBuffer.allocate(bytes.length + 1).put(bytes).put((byte) 0).flip();
        assertThat(BeaconCodec.decode(longer)).isEmpty();
    }

    @Test
    void rejectsNegativeOrExcessivePointCounts() {
        assertThat(BeaconCodec.decode(withCount(beacon(0), -1))).isEmpty();
        assertThat(BeaconCodec.decode(withCount(beacon(0), Integer.MIN_VALUE))).isEmpty();
        // 121 points, with the bytes really there: still too many for one MTU.
        ByteBuffer tooMany = ByteBuffer.allocate(BeaconCodec.HEADER_BYTES + 121 * 12)
                .put(BeaconCodec.encode(beacon(0))).putInt(24, 121).position(0);
        assertThat(BeaconCodec.decode(tooMany)).isEmpty();
    }

    @Test
    void rejectsUnknownModes() {
        for (short mode : new short[] {-1, 6, 999}) {
            ByteBuffer b = ByteBuffer.wrap(BeaconCodec.encode(beacon(1)));
            b.putShort(8, mode);
            assertThat(BeaconCodec.decode(b)).as("mode %d", mode).isEmpty();
        }
    }

    private static ByteBuffer withCount(Beacon b, int n) {
        ByteBuffer buf = ByteBuffer.wrap(BeaconCodec.encode(b));
        buf.putInt(24, n);
        return buf;
    }
}
