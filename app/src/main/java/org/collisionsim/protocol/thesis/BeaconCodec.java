package org.collisionsim.protocol.thesis;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/**
 * The beacon wire format of SPEC §8 (thesis figure 22), big-endian:
 * {@code id short | event short | numSeq int | mode short | idEv short | speed float | Δt long | n int |
 * n × (x, y, z float)}. Decoding rejects anything that is not exactly one well-formed beacon; it never throws
 * for bad input, so the drone's inbox can count and skip it.
 */
public final class BeaconCodec {

    public static final int HEADER_BYTES = 28;
    public static final int POINT_BYTES = 12;
    /** The largest valid datagram: a full beacon of {@link Beacon#MAX_POINTS} points. */
    public static final int MAX_BYTES = HEADER_BYTES + Beacon.MAX_POINTS * POINT_BYTES;

    private BeaconCodec() {
    }

    public static int encodedBytes(Beacon beacon) {
        return HEADER_BYTES + beacon.points().size() * POINT_BYTES;
    }

    public static byte[] encode(Beacon beacon) {
        ByteBuffer out = ByteBuffer.allocate(encodedBytes(beacon));
        encode(beacon, out);
        return out.array();
    }

    /** Clears {@code out}, writes the beacon and flips it, ready to send. */
    public static void encode(Beacon beacon, ByteBuffer out) {
        out.clear().order(ByteOrder.BIG_ENDIAN);
        out.putShort(beacon.droneId())
                .putShort(beacon.eventCount())
                .putInt(beacon.sequence())
                .putShort(beacon.state().code())
                .putShort(beacon.avoidingId())
                .putFloat(beacon.speedMps())
                .putLong(beacon.ageNanos())
                .putInt(beacon.points().size());
        for (Beacon.BeaconPoint p : beacon.points()) {
            out.putFloat(p.x()).putFloat(p.y()).putFloat(p.z());
        }
        out.flip();
    }

    /**
     * The beacon in {@code in} from its position to its limit, or empty if the datagram is short, truncated,
     * has a point count outside [0, 120], trailing bytes, an unknown mode, or a speed or point that is not a finite
     * number. Leaves {@code in}'s position as it was.
     */
    public static Optional<Beacon> decode(ByteBuffer in) {
        ByteBuffer b = in.slice().order(ByteOrder.BIG_ENDIAN);
        if (b.remaining() < HEADER_BYTES) {
            return Optional.empty();
        }
        short id = b.getShort();
        short event = b.getShort();
        int sequence = b.getInt();
        short mode = b.getShort();
        short avoiding = b.getShort();
        float speed = b.getFloat();
        long age = b.getLong();
        int n = b.getInt();
        if (n < 0 || n > Beacon.MAX_POINTS || b.remaining() != n * POINT_BYTES || !isKnownMode(mode)) {
            return Optional.empty();
        }
        if (!Float.isFinite(speed)) {
            return Optional.empty();
        }
        List<Beacon.BeaconPoint> points = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            Beacon.BeaconPoint p = new Beacon.BeaconPoint(b.getFloat(), b.getFloat(), b.getFloat());
            if (!Float.isFinite(p.x()) || !Float.isFinite(p.y()) || !Float.isFinite(p.z())) {
                return Optional.empty(); // a NaN position would poison every distance the receivers compute
            }
            points.add(p);
        }
        return Optional.of(new Beacon(id, event, sequence, ProtocolState.ofCode(mode), avoiding, speed, age, points));
    }

    private static boolean isKnownMode(short code) {
        for (ProtocolState s : ProtocolState.values()) {
            if (s.code() == code) {
                return true;
            }
        }
        return false;
    }
}
