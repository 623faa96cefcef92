package org.collisionsim.mavlink;

import io.dronefleet.mavlink.ardupilotmega.EkfStatusReport;
import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.MavDataStream;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionItemReached;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import io.dronefleet.mavlink.common.ParamValue;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavState;
import io.dronefleet.mavlink.minimal.MavType;
import io.dronefleet.mavlink.util.EnumValue;
import io.dronefleet.mavlink.MavlinkMessage;
import java.util.List;
import java.util.Set;
import java.util.function.Consumer;
import java.util.function.IntPredicate;
import org.collisionsim.clock.SimClock;

/**
 * One drone as the controller sees it, split as MAVSDK splits a system: its {@link MavConnection} (frames, address,
 * silence), its {@link Telemetry}, its {@link Action}s and its {@link MissionTransfer}. This class routes what
 * arrives to them and does the connection's periodic duties (ground-station heartbeat, stream requests, link
 * loss); everything runs on the run's event loop.
 */
public final class Drone {

    /** Every message the drone and its orders read; the codec skips the rest of the telemetry undecoded. */
    private static final IntPredicate READS = MavCodec.ids(Set.of(Heartbeat.class, GlobalPositionInt.class,
            EkfStatusReport.class, MissionCurrent.class, MissionItemReached.class, Statustext.class, CommandAck.class,
            ParamValue.class, MissionAck.class, MissionCount.class, io.dronefleet.mavlink.common.MissionItem.class,
            MissionItemInt.class, MissionRequest.class, MissionRequestInt.class));
    /** EKF_STATUS_REPORT: only read to know when the drone can arm. */
    private static final int EKF_RATE_HZ = 1;
    private static final long GCS_HEARTBEAT_PERIOD_NANOS = 1_000_000_000L;
    private static final long STREAM_RETRY_NANOS = 3_000_000_000L;

    private final int id;
    private final SimClock clock;
    private final MavControllerConfig config;
    private final MavConnection connection;
    private final CommandTracker tracker;
    private final Telemetry telemetry;
    private final Action action;
    private final MissionTransfer mission;
    private long streamRequestNanos = -1;
    private long lastGcsHeartbeatNanos = Long.MIN_VALUE / 2; // "long ago", without overflow in now - last

    /**
     * @param transport  writes one encoded frame to the drone
     * @param overSocket the vehicle is outside the JVM (SITL, a VM, MAVProxy)
     * @param warnings   where what goes wrong without failing an order is said
     */
    Drone(int id, SimClock clock, MavControllerConfig config, Consumer<byte[]> transport, boolean overSocket,
          Consumer<String> warnings) {
        this.id = id;
        this.clock = clock;
        this.config = config;
        this.connection = new MavConnection(clock, config, transport, overSocket, READS);
        this.tracker = new CommandTracker(clock, config.commandTimeout(), config.retries());
        this.telemetry = new Telemetry(id, clock, warnings);
        this.action = new Action(id, clock, config, connection, telemetry, tracker, warnings);
        this.mission = new MissionTransfer(id, action, warnings);
    }

    public int id() {
        return id;
    }

    public Telemetry telemetry() {
        return telemetry;
    }

    public Action action() {
        return action;
    }

    public MissionTransfer mission() {
        return mission;
    }

    /** The telemetry's snapshot, the one thing every user of a drone reads. */
    public DroneState state() {
        return telemetry.state();
    }

    /** Whether the drone, once online, has sent nothing for the link timeout: it is lost. */
    public boolean silent() {
        return telemetry.online() && connection.quiet();
    }

    /**
     * Orders and order steps re-sent after a timeout so far, and mission transfers begun again.
     */
    public long resends() {
        return tracker.resends() + mission.restarts();
    }

    // ---------------------------------------------------------------- from the controller

    /** Bytes from the drone (a datagram or a TCP read). */
    void receive(byte[] data, int off, int count) {
        // no iterator and no copy: this runs for every datagram
        List<MavlinkMessage<?>> messages = connection.decode(data, off, count);
        for (int i = 0; i < messages.size(); i++) {
            if (!connection.accept(messages.get(i))) {
                continue; // another vehicle on a shared link
            }
            Object payload = messages.get(i).getPayload();
            if (telemetry.handle(payload)) {
                requestStreams(); // SITL sends only HEARTBEAT until asked
            }
            action.drain();
            tracker.onPacket(payload, connection);
        }
    }

    /** Periodic work: timeouts, repeated RC override, ground-station heartbeat, stream re-requests, link loss. */
    void tick() {
        action.drain();
        long now = clock.nanos();
        tracker.tick(connection);
        if (!telemetry.online()) {
            return;
        }
        action.tick(now);
        if (now - lastGcsHeartbeatNanos >= GCS_HEARTBEAT_PERIOD_NANOS) {
            lastGcsHeartbeatNanos = now;
            connection.send(Heartbeat.builder()
                    .type(MavType.MAV_TYPE_GCS)
                    .autopilot(MavAutopilot.MAV_AUTOPILOT_INVALID)
                    .systemStatus(MavState.MAV_STATE_ACTIVE)
                    .mavlinkVersion(3)
                    .build());
        }
        if (!telemetry.state().hasPosition() && now - streamRequestNanos >= STREAM_RETRY_NANOS) {
            requestStreams();
        }
        if (connection.quiet() && !tracker.idle()) {
            tracker.failAll(CommandResult.LINK_LOST);
        }
    }

    /** The connection is gone (TCP closed, controller closing): every pending order fails. */
    void linkLost() {
        action.drain();
        tracker.failAll(CommandResult.LINK_LOST);
    }

    long framesReceived() {
        return connection.framesReceived();
    }

    long framesSent() {
        return connection.framesSent();
    }

    long framesDropped() {
        return connection.framesDropped();
    }

    /**
     * Only the streams the run reads (3.5.7 has no SET_MESSAGE_INTERVAL): POSITION (GLOBAL_POSITION_INT) and
     * EXTENDED_STATUS (MISSION_CURRENT, which alone tells the protocol that a drone has turned onto its next leg)
     * at the configured rate, EXTRA3 (EKF_STATUS_REPORT) slowly. Asking for ALL at 10 Hz made SITL send about 250
     * frames a second per drone, most of them never read (docs/sitl.md).
     */
    private void requestStreams() {
        streamRequestNanos = clock.nanos();
        requestStream(MavDataStream.MAV_DATA_STREAM_POSITION, config.streamRateHz());
        requestStream(MavDataStream.MAV_DATA_STREAM_EXTENDED_STATUS, config.streamRateHz());
        requestStream(MavDataStream.MAV_DATA_STREAM_EXTRA3, EKF_RATE_HZ);
    }

    private void requestStream(MavDataStream stream, int rateHz) {
        connection.send(RequestDataStream.builder()
                .targetSystem(connection.targetSystem())
                .targetComponent(connection.targetComponent())
                .reqStreamId(EnumValue.of(stream).value())
                .reqMessageRate(rateHz)
                .startStop(1)
                .build());
    }
}
