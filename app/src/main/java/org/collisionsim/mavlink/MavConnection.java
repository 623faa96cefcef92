package org.collisionsim.mavlink;

import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import java.util.List;
import java.util.function.Consumer;
import java.util.function.IntPredicate;
import org.collisionsim.clock.SimClock;

/**
 * The MAVLink connection to one drone: frames out and in through the codec, the drone's address (learnt from its
 * first autopilot HEARTBEAT; other vehicles on a shared link are ignored), and how long it has been silent. What an
 * {@link Order} may use of a drone is this ({@link DroneLink}).
 */
final class MavConnection implements DroneLink {

    /**
     * A vehicle outside the JVM is declared silent only after this much wall time without a frame, too: a host
     * starved of CPU (the vehicle's process, or this one) must not turn a healthy vehicle into a lost one, whatever
     * the speed-up.
     */
    private static final long SILENCE_WALL_FLOOR_NANOS = 3_000_000_000L;

    private final SimClock clock;
    private final MavControllerConfig config;
    private final Consumer<byte[]> transport;
    /** Over a socket: its silence is also measured in wall time ({@link #SILENCE_WALL_FLOOR_NANOS}). */
    private final boolean overSocket;
    private final MavCodec codec;
    private int targetSystem = 1;
    private int targetComponent = 1;
    private boolean addressed;
    private boolean missionIntPreferred = true;
    /** Learnt once per drone: probing DO_SET_MODE on every mode change costs a round trip when it matters most. */
    private boolean setModeMessagePreferred;
    private long lastFrameNanos = -1;
    private long lastFrameWallNanos;

    /**
     * @param transport  writes one encoded frame to the drone
     * @param overSocket the vehicle is outside the JVM (SITL, a VM, MAVProxy)
     * @param reads      the messages decoded; the codec checks and skips the others
     */
    MavConnection(SimClock clock, MavControllerConfig config, Consumer<byte[]> transport, boolean overSocket,
                  IntPredicate reads) {
        this.clock = clock;
        this.config = config;
        this.transport = transport;
        this.overSocket = overSocket;
        this.codec = new MavCodec(MavCodec.GCS_SYSTEM_ID, MavCodec.GCS_COMPONENT_ID, MavCodec.Version.V1, reads);
    }

    /** The whole messages among the bytes received (a datagram or a TCP read); the codec's list, not a copy. */
    List<MavlinkMessage<?>> decode(byte[] data, int off, int count) {
        return codec.decode(data, off, count);
    }

    /**
     * Whether a decoded message is this drone's (noting the frame's time if so). The first autopilot HEARTBEAT
     * fixes its address; from then on the messages of other systems on a shared link are dropped.
     */
    boolean accept(MavlinkMessage<?> message) {
        if (addressed && message.getOriginSystemId() != targetSystem) {
            return false;
        }
        if (!addressed && message.getPayload() instanceof Heartbeat hb
                && hb.autopilot().entry() != MavAutopilot.MAV_AUTOPILOT_INVALID) {
            targetSystem = message.getOriginSystemId();
            targetComponent = message.getOriginComponentId();
            addressed = true;
        }
        lastFrameNanos = clock.nanos();
        if (overSocket) {
            lastFrameWallNanos = System.nanoTime();
        }
        return true;
    }

    /** The link timeout has passed without a frame, on the run's clock and, over a socket, on the wall clock too. */
    boolean quiet() {
        return clock.nanos() - lastFrameNanos > config.linkTimeout().toNanos()
                && (!overSocket || System.nanoTime() - lastFrameWallNanos > SILENCE_WALL_FLOOR_NANOS);
    }

    long framesReceived() {
        return codec.received();
    }

    long framesSent() {
        return codec.sent();
    }

    long framesDropped() {
        return codec.dropped();
    }

    @Override
    public void send(Object payload) {
        transport.accept(codec.encode(payload));
    }

    @Override
    public int targetSystem() {
        return targetSystem;
    }

    @Override
    public int targetComponent() {
        return targetComponent;
    }

    @Override
    public long nanos() {
        return clock.nanos();
    }

    @Override
    public boolean missionIntPreferred() {
        return missionIntPreferred;
    }

    @Override
    public void missionIntPreferred(boolean preferred) {
        missionIntPreferred = preferred;
    }

    @Override
    public boolean setModeMessagePreferred() {
        return setModeMessagePreferred;
    }

    @Override
    public void setModeMessagePreferred(boolean preferred) {
        setModeMessagePreferred = preferred;
    }
}
