package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.MavlinkMessage;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.collisionsim.mavlink.MavCodec;

/**
 * An emulated copter's MAVLink port, whatever carries its bytes (a socket of the {@link EmulatorHost}, an
 * in-memory link on virtual time): frames in are decoded and handed to the copter, what it queued is encoded.
 */
final class CopterPort {

    /** How often every copter of a driver (the run's backend, the emulate command's host) is advanced. */
    static final Duration PHYSICS_TICK = Duration.ofMillis(20);

    private final EmulatedCopter copter;
    // ArduPilot speaks MAVLink 2 until it hears a MAVLink 1 ground station
    private final MavCodec codec;

    CopterPort(EmulatedCopter copter) {
        this.copter = copter;
        this.codec = new MavCodec(copter.systemId(), copter.componentId(), MavCodec.Version.V2);
    }

    EmulatedCopter copter() {
        return copter;
    }

    /** Hands every whole message in {@code data} to the copter, at simulated time {@code nowNanos}. */
    void received(byte[] data, int length, long nowNanos) {
        for (MavlinkMessage<?> m : codec.decode(data, 0, length)) {
            copter.handle(m.getOriginSystemId(), m.getOriginComponentId(), m.getPayload(), nowNanos);
        }
    }

    /** What the copter queued since the last call, encoded, in order. */
    List<byte[]> outgoing() {
        List<Object> payloads = copter.drainOutgoing();
        List<byte[]> frames = new ArrayList<>(payloads.size());
        for (Object payload : payloads) {
            frames.add(codec.encode(payload));
        }
        return frames;
    }

    /** Frames received that were dropped (bad checksum, unknown message, garbage). */
    long badFrames() {
        return codec.dropped();
    }
}
