package org.collisionsim.mavlink;

import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.ardupilotmega.EkfStatusReport;
import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.MavDataStream;
import io.dronefleet.mavlink.common.MavParamType;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionClearAll;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionItemReached;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import io.dronefleet.mavlink.common.MissionSetCurrent;
import io.dronefleet.mavlink.common.ParamSet;
import io.dronefleet.mavlink.common.ParamValue;
import io.dronefleet.mavlink.common.RcChannelsOverride;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavState;
import io.dronefleet.mavlink.minimal.MavType;
import io.dronefleet.mavlink.util.EnumValue;
import java.util.List;
import java.util.Queue;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;
import java.util.function.Function;
import java.util.function.IntPredicate;
import java.util.function.Supplier;
import org.collisionsim.clock.SimClock;
import org.collisionsim.geo.GeoPoint;
import org.collisionsim.mission.MissionItem;

/**
 * One drone as the controller sees it: its telemetry snapshot and its services (action, mission). Orders may be
 * requested from any thread; they are executed, and their futures completed, on the MAVLink I/O thread, which
 * alone calls the package-private {@link #receive} and {@link #tick}.
 */
public final class Drone {

    /** Every message the drone and its orders read; the codec skips the rest of the telemetry undecoded. */
    private static final IntPredicate READS = MavCodec.ids(Set.of(Heartbeat.class, GlobalPositionInt.class,
            EkfStatusReport.class, MissionCurrent.class, MissionItemReached.class, Statustext.class, CommandAck.class,
            ParamValue.class, MissionAck.class, MissionCount.class, io.dronefleet.mavlink.common.MissionItem.class,
            MissionItemInt.class, MissionRequest.class, MissionRequestInt.class));
    /** EKF_STATUS_REPORT: only read to know when the drone can arm. */
    private static final int EKF_RATE_HZ = 1;
    private static final int EKF_POS_HORIZ_ABS = 16;
    private static final int EKF_CONST_POS_MODE = 128;
    private static final int MODE_FLAG_SAFETY_ARMED = 128;
    private static final int RC_THROTTLE_MID = 1500;
    private static final long OVERRIDE_PERIOD_NANOS = 500_000_000L;
    private static final long GCS_HEARTBEAT_PERIOD_NANOS = 1_000_000_000L;
    private static final long STREAM_RETRY_NANOS = 3_000_000_000L;
    /** Above this, or climbing faster than that, the drone has left the ground (a take-off under way). */
    private static final double AIRBORNE_M = 0.1;
    private static final double CLIMBING_MPS = 0.2;
    /**
     * A vehicle outside the JVM is declared silent only after this much wall time without a frame, too: a host
     * starved of CPU (the vehicle's process, or this one) must not turn a healthy vehicle into a lost one, whatever
     * the speed-up.
     */
    private static final long SILENCE_WALL_FLOOR_NANOS = 3_000_000_000L;
    /** Whole mission transfers (clear, upload, read-back) tried before the setup fails. */
    private static final int MISSION_TRANSFERS = 4;

    private final int id;
    private final SimClock clock;
    private final MavControllerConfig config;
    private final Consumer<byte[]> transport;
    /** Over a socket: its silence is also measured in wall time ({@link #SILENCE_WALL_FLOOR_NANOS}). */
    private final boolean overSocket;
    private final Consumer<String> warnings;
    private final MavCodec codec = new MavCodec(MavCodec.GCS_SYSTEM_ID, MavCodec.GCS_COMPONENT_ID,
            MavCodec.Version.V1, READS);
    private final CommandTracker tracker;
    private final Queue<Order<?>> requested = new ConcurrentLinkedQueue<>();
    private final List<DroneListener> listeners = new CopyOnWriteArrayList<>();
    private final Link link = new Link();
    private final VehicleClockRate clockRate = new VehicleClockRate();

    private volatile DroneState state = new DroneState(new GeoPoint(0, 0, 0), 0, 0, 0, 0, 0, CopterMode.UNKNOWN,
            false, false, -1, -1, -1);
    private volatile boolean online;
    private volatile boolean overrideActive;
    private final AtomicInteger transferRestarts = new AtomicInteger();
    /** LAND orders so far: a composite stops at its next step once one more has been given. */
    private final AtomicInteger landOrders = new AtomicInteger();
    private volatile String lastStatusText = "";
    private volatile double vehicleClockRate = Double.NaN;
    private volatile long vehicleBootMs = -1;
    private int targetSystem = 1;
    private int targetComponent = 1;
    private boolean missionIntPreferred = true;
    /** Learnt once per drone: probing DO_SET_MODE on every mode change costs a round trip when it matters most. */
    private volatile boolean setModeMessagePreferred;
    /** Set by the first LAND: no later order may take the drone out of it (a stop's LOITER queued behind). */
    private volatile boolean landing;
    private volatile long lastPacketNanos = -1;
    private volatile long lastPacketWallNanos;
    private long streamRequestNanos = -1;
    private long lastOverrideNanos = Long.MIN_VALUE / 2; // "long ago", without overflow in now - last
    private long lastGcsHeartbeatNanos = Long.MIN_VALUE / 2;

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
        this.transport = transport;
        this.overSocket = overSocket;
        this.warnings = warnings;
        this.tracker = new CommandTracker(clock, config.commandTimeout(), config.retries());
    }

    public int id() {
        return id;
    }

    public DroneState state() {
        return state;
    }

    /** A HEARTBEAT has been received from this drone. */
    public boolean online() {
        return online;
    }

    /** Whether the drone, once online, has sent nothing for the link timeout: it is lost. */
    public boolean silent() {
        return online() && quietSinceLastFrame();
    }

    /** The link timeout has passed without a frame, on the run's clock and, over a socket, on the wall clock too. */
    private boolean quietSinceLastFrame() {
        return clock.nanos() - lastPacketNanos > config.linkTimeout().toNanos()
                && (!overSocket || System.nanoTime() - lastPacketWallNanos > SILENCE_WALL_FLOOR_NANOS);
    }

    /** The last STATUSTEXT the drone sent (e.g. why it refused to arm), or "". */
    public String lastStatusText() {
        return lastStatusText;
    }

    /**
     * Vehicle seconds per simulated second, measured from GLOBAL_POSITION_INT.time_boot_ms, or NaN until ten
     * simulated seconds of telemetry; under 1 when the vehicle could not keep up with the requested speed-up.
     */
    /** The vehicle's own time since boot in its latest position report (time_boot_ms), or -1 before one. */
    public long vehicleBootMs() {
        return vehicleBootMs;
    }

    /**
     * Orders and order steps re-sent after a timeout so far, and mission transfers begun again (read after the
     * I/O has stopped, or approximately).
     */
    public long resends() {
        return tracker.resends() + transferRestarts.get();
    }

    public double vehicleClockRate() {
        return vehicleClockRate;
    }

    public void addListener(DroneListener listener) {
        listeners.add(listener);
    }

    // ---------------------------------------------------------------- orders

    public CompletableFuture<CommandResult> setParam(String name, float value) {
        return submit(new ReplyOrder("param " + name, l -> ParamSet.builder()
                .targetSystem(l.targetSystem())
                .targetComponent(l.targetComponent())
                .paramId(name)
                .paramValue(value)
                .paramType(MavParamType.MAV_PARAM_TYPE_REAL32)
                .build(),
                m -> m instanceof ParamValue pv && pv.paramId().trim().equals(name)
                        ? (sameFloat(pv.paramValue(), value) ? CommandResult.OK : CommandResult.FAILED)
                        : null));
    }

    public CompletableFuture<CommandResult> setMode(CopterMode mode) {
        return submit(new ModeOrder(mode));
    }

    /** Arms; a refusal (pre-arm checks) is retried during the configured window and then logged with its reason. */
    public CompletableFuture<CommandResult> arm() {
        CompletableFuture<CommandResult> f = submit(CommandOrder.retryingRefusals("arm",
                CommandOrder.CMD_COMPONENT_ARM_DISARM, config.armRetryWindow(), 1));
        return f.whenComplete((r, e) -> {
            if (r == CommandResult.DENIED || r == CommandResult.FAILED || r == CommandResult.UNSUPPORTED) {
                warnings.accept("drone " + id + " refused to arm (" + r + "): " + lastStatusText);
            }
        });
    }

    /**
     * NAV_TAKEOFF. ArduCopter refuses a take-off once it is off the ground, so when the answer to the first copy was
     * lost, the re-sent copy is refused although the drone is climbing: above the ground or climbing, that is done
     * (the armed flag may be a lost HEARTBEAT behind).
     */
    public CompletableFuture<CommandResult> takeOff(double altitudeM) {
        CommandOrder order = new CommandOrder("take-off", CommandOrder.CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0,
                (float) altitudeM);
        return submit(order).thenApply(r -> r == CommandResult.FAILED && order.resent()
                && (state.relativeAltM() > AIRBORNE_M || -state.velocityDownMps() > CLIMBING_MPS)
                ? CommandResult.OK : r);
    }

    /** DO_CHANGE_SPEED: ground speed (type 1), throttle unchanged (-1). */
    public CompletableFuture<CommandResult> setSpeed(double speedMps) {
        return submit(new CommandOrder("speed", CommandOrder.CMD_DO_CHANGE_SPEED, 1, (float) speedMps, -1));
    }

    public CompletableFuture<CommandResult> setCurrentWaypoint(int seq) {
        return submit(new ReplyOrder("current waypoint " + seq, l -> MissionSetCurrent.builder()
                .targetSystem(l.targetSystem())
                .targetComponent(l.targetComponent())
                .seq(seq)
                .build(),
                m -> m instanceof MissionCurrent mc && mc.seq() == seq ? CommandResult.OK : null));
    }

    /**
     * Throttle stick to the middle (RC_CHANNELS_OVERRIDE, no answer), re-sent every 0.5 s of simulated time until
     * {@link #releaseControl()}: ArduCopter's override times out, and LOITER without throttle descends.
     */
    public CompletableFuture<CommandResult> takeControl() {
        return submit(ReplyOrder.unanswered("take control", l -> override(true)));
    }

    public CompletableFuture<CommandResult> releaseControl() {
        return submit(ReplyOrder.unanswered("release control", l -> override(false)));
    }

    /**
     * Switched when the order goes out, in queue order: a resume (AUTO, release) followed at once by a stop (take
     * control, LOITER) must end under control, not in LOITER without throttle, sinking.
     */
    private RcChannelsOverride override(boolean active) {
        overrideActive = active;
        return rcOverride(active ? RC_THROTTLE_MID : 0);
    }

    /** Guided go-to (the drone must be in GUIDED): MISSION_ITEM with current = 2, answered by MISSION_ACK. */
    public CompletableFuture<CommandResult> moveTo(GeoPoint targetRelAlt) {
        MissionItem item = MissionItem.waypoint(targetRelAlt);
        return submit(new ReplyOrder("move to " + targetRelAlt,
                l -> MissionMessages.toItem(item, 0, MissionMessages.CURRENT_GUIDED_GOTO, l), Drone::missionAck));
    }

    public CompletableFuture<CommandResult> clearMission() {
        return submit(new ReplyOrder("clear mission", l -> MissionClearAll.builder()
                .targetSystem(l.targetSystem())
                .targetComponent(l.targetComponent())
                .build(), Drone::missionAck));
    }

    /** @param items seq 0 (home) first */
    public CompletableFuture<CommandResult> uploadMission(List<MissionItem> items) {
        return submit(new MissionUploadOrder(items));
    }

    public CompletableFuture<MissionDownload> downloadMission() {
        return submit(new MissionDownloadOrder());
    }

    /**
     * LAND, final: the orders queued before it are cancelled, every later order but LAND fails as DENIED, and
     * composites begun before it send none of their remaining steps, so that an order chain under way (take
     * control, then LOITER; a start sequence's AUTO) cannot undo it.
     */
    public CompletableFuture<CommandResult> land() {
        landing = true;
        landOrders.incrementAndGet();
        return setMode(CopterMode.LAND);
    }

    // ---------------------------------------------------------------- composites (SPEC §5)

    /**
     * Setup: BATT_CAPACITY, clear, upload, then read back and compare (seq 0 is left out: the drone puts its own
     * home there).
     */
    public CompletableFuture<CommandResult> setup(List<MissionItem> upload, float battCapacityMah) {
        int lands = landOrders.get();
        return setParam("BATT_CAPACITY", battCapacityMah)
                .thenCompose(next(lands, () -> transferMission(upload, MISSION_TRANSFERS)));
    }

    /**
     * Clear, upload and read back the mission; a transfer that fails (the vehicle gave up waiting for an item, an
     * item read back wrong) is begun again from the clear, as a ground station does, at most {@code attempts}
     * times in all.
     */
    private CompletableFuture<CommandResult> transferMission(List<MissionItem> upload, int attempts) {
        int lands = landOrders.get();
        // the read-back decides: an upload whose last answer was lost may still have stored the whole mission
        return clearMission()
                .thenCompose(next(lands, () -> uploadMission(upload)))
                .thenCompose(r -> r == CommandResult.LINK_LOST || landOrders.get() != lands ? done(r)
                        : downloadMission().thenApply(d -> compare(upload, d)))
                .thenCompose(r -> {
                    if (r.ok() || attempts <= 1 || r == CommandResult.LINK_LOST || landOrders.get() != lands) {
                        return done(r);
                    }
                    transferRestarts.incrementAndGet();
                    return transferMission(upload, attempts - 1);
                });
    }

    public CompletableFuture<CommandResult> takeOffSequence(double altitudeM) {
        int lands = landOrders.get();
        return setMode(CopterMode.GUIDED)
                .thenCompose(next(lands, this::arm))
                .thenCompose(next(lands, () -> takeOff(altitudeM)));
    }

    public CompletableFuture<CommandResult> startMission(double speedMps, int firstSeq) {
        int lands = landOrders.get();
        return setSpeed(speedMps)
                .thenCompose(next(lands, () -> setCurrentWaypoint(firstSeq)))
                .thenCompose(next(lands, () -> setMode(CopterMode.AUTO)));
    }

    public CompletableFuture<CommandResult> stop() {
        int lands = landOrders.get();
        return takeControl().thenCompose(next(lands, () -> setMode(CopterMode.LOITER)));
    }

    /**
     * A composite's next step: sent if the previous one succeeded and no LAND was ordered since the composite
     * began (a run aborting mid-start must not see AUTO sent after its LAND); FAILED if one was.
     */
    private Function<CommandResult, CompletableFuture<CommandResult>> next(int landsAtStart,
            Supplier<CompletableFuture<CommandResult>> step) {
        return r -> !r.ok() ? done(r) : landOrders.get() != landsAtStart ? done(CommandResult.FAILED) : step.get();
    }

    private static CompletableFuture<CommandResult> done(CommandResult r) {
        return CompletableFuture.completedFuture(r);
    }

    private CommandResult compare(List<MissionItem> sent, MissionDownload read) {
        if (!read.result().ok()) {
            return read.result();
        }
        if (read.items().size() != sent.size()) {
            warnings.accept("drone " + id + " holds " + read.items().size() + " mission items, " + sent.size()
                    + " were sent");
            return CommandResult.FAILED;
        }
        for (int seq = 1; seq < sent.size(); seq++) {
            if (!MissionMessages.sameItem(sent.get(seq), read.items().get(seq))) {
                warnings.accept("drone " + id + " mission item " + seq + " reads back as " + read.items().get(seq)
                        + ", sent " + sent.get(seq));
                return CommandResult.FAILED;
            }
        }
        return CommandResult.OK;
    }

    private <T> CompletableFuture<T> submit(Order<T> order) {
        requested.add(order);
        return order.future;
    }

    private static CommandResult missionAck(Object m) {
        return m instanceof MissionAck ack ? MavResults.fromMissionResult(ack.type().value()) : null;
    }

    private static boolean sameFloat(float a, float b) {
        return Math.abs(a - b) <= 1e-6 * Math.max(1, Math.abs(b));
    }

    private RcChannelsOverride rcOverride(int throttle) {
        // 0 on the other channels gives them back to the (absent) radio
        return RcChannelsOverride.builder()
                .targetSystem(targetSystem)
                .targetComponent(targetComponent)
                .chan3Raw(throttle)
                .build();
    }

    // ---------------------------------------------------------------- I/O thread

    /** Bytes from the drone (a datagram or a TCP read). */
    void receive(byte[] data, int off, int count) {
        for (MavlinkMessage<?> message : codec.decode(data, off, count)) {
            if (online && message.getOriginSystemId() != targetSystem) {
                continue; // another vehicle on a shared link
            }
            Object payload = message.getPayload();
            if (payload instanceof Heartbeat hb && hb.autopilot().entry() != MavAutopilot.MAV_AUTOPILOT_INVALID
                    && !online) {
                targetSystem = message.getOriginSystemId();
                targetComponent = message.getOriginComponentId();
            }
            lastPacketNanos = clock.nanos();
            if (overSocket) {
                lastPacketWallNanos = System.nanoTime();
            }
            handleTelemetry(payload);
            drainRequests();
            tracker.onPacket(payload, link);
        }
    }

    /** Periodic work: timeouts, repeated RC override, ground-station heartbeat, stream re-requests, link loss. */
    void tick() {
        drainRequests();
        long now = clock.nanos();
        tracker.tick(link);
        if (!online) {
            return;
        }
        if (overrideActive && now - lastOverrideNanos >= OVERRIDE_PERIOD_NANOS) {
            lastOverrideNanos = now;
            link.send(rcOverride(RC_THROTTLE_MID));
        }
        if (now - lastGcsHeartbeatNanos >= GCS_HEARTBEAT_PERIOD_NANOS) {
            lastGcsHeartbeatNanos = now;
            link.send(Heartbeat.builder()
                    .type(MavType.MAV_TYPE_GCS)
                    .autopilot(MavAutopilot.MAV_AUTOPILOT_INVALID)
                    .systemStatus(MavState.MAV_STATE_ACTIVE)
                    .mavlinkVersion(3)
                    .build());
        }
        if (!state.hasPosition() && now - streamRequestNanos >= STREAM_RETRY_NANOS) {
            requestStreams();
        }
        if (quietSinceLastFrame() && !tracker.idle()) {
            tracker.failAll(CommandResult.LINK_LOST);
        }
    }

    /** The connection is gone (TCP closed, controller closing): every pending order fails. */
    void linkLost() {
        drainRequests();
        tracker.failAll(CommandResult.LINK_LOST);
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

    private void drainRequests() {
        for (Order<?> o; (o = requested.poll()) != null; ) {
            boolean isLand = o instanceof ModeOrder m && m.isLand();
            if (landing && !isLand) {
                refuse(o);
                continue;
            }
            if (isLand) {
                tracker.failQueued(CommandResult.DENIED);
            }
            tracker.submit(o);
        }
    }

    private static <T> void refuse(Order<T> o) {
        o.future.complete(o.failure(CommandResult.DENIED));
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
        link.send(RequestDataStream.builder()
                .targetSystem(targetSystem)
                .targetComponent(targetComponent)
                .reqStreamId(EnumValue.of(stream).value())
                .reqMessageRate(rateHz)
                .startStop(1)
                .build());
    }

    private void handleTelemetry(Object payload) {
        DroneState s = state;
        DroneState next = s;
        if (payload instanceof Heartbeat hb) {
            if (hb.autopilot().entry() == MavAutopilot.MAV_AUTOPILOT_INVALID) {
                return; // another ground station
            }
            boolean armed = (hb.baseMode().value() & MODE_FLAG_SAFETY_ARMED) != 0;
            next = new DroneState(s.position(), s.relativeAltM(), s.velocityNorthMps(), s.velocityEastMps(),
                    s.velocityDownMps(), s.headingDeg(), CopterMode.of(hb.customMode()), armed, s.gpsReady(),
                    s.currentWaypoint(), s.lastReachedWaypoint(), s.positionNanos());
            if (!online) {
                online = true;
                requestStreams(); // SITL sends only HEARTBEAT until asked
            }
        } else if (payload instanceof GlobalPositionInt p) {
            clockRate.sample(p.timeBootMs(), clock.nanos());
            vehicleBootMs = p.timeBootMs();
            vehicleClockRate = clockRate.rate();
            if (p.lat() == 0 && p.lon() == 0) {
                return; // ArduCopter's "no position yet", sent for the first seconds after boot
            }
            if (Math.abs((long) p.lat()) > 900_000_000 || Math.abs((long) p.lon()) > 1_800_000_000) {
                return; // a corrupt frame with a valid checksum (found by fuzzing): no position at all
            }
            double vn = p.vx() / 100.0;
            double ve = p.vy() / 100.0;
            double heading = p.hdg() == 0xFFFF ? s.headingDeg() : p.hdg() / 100.0;
            next = new DroneState(new GeoPoint(p.lat() / 1e7, p.lon() / 1e7, p.alt() / 1000.0),
                    p.relativeAlt() / 1000.0, vn, ve, p.vz() / 100.0, heading, s.mode(), s.armed(), s.gpsReady(),
                    s.currentWaypoint(), s.lastReachedWaypoint(), clock.nanos());
        } else if (payload instanceof EkfStatusReport ekf) {
            int flags = ekf.flags().value();
            boolean ready = (flags & EKF_POS_HORIZ_ABS) != 0 && (flags & EKF_CONST_POS_MODE) == 0;
            next = new DroneState(s.position(), s.relativeAltM(), s.velocityNorthMps(), s.velocityEastMps(),
                    s.velocityDownMps(), s.headingDeg(), s.mode(), s.armed(), ready, s.currentWaypoint(),
                    s.lastReachedWaypoint(), s.positionNanos());
        } else if (payload instanceof MissionCurrent mc) {
            next = new DroneState(s.position(), s.relativeAltM(), s.velocityNorthMps(), s.velocityEastMps(),
                    s.velocityDownMps(), s.headingDeg(), s.mode(), s.armed(), s.gpsReady(), mc.seq(),
                    s.lastReachedWaypoint(), s.positionNanos());
        } else if (payload instanceof MissionItemReached r) {
            next = new DroneState(s.position(), s.relativeAltM(), s.velocityNorthMps(), s.velocityEastMps(),
                    s.velocityDownMps(), s.headingDeg(), s.mode(), s.armed(), s.gpsReady(), s.currentWaypoint(),
                    r.seq(), s.positionNanos());
            if (r.seq() != s.lastReachedWaypoint()) {
                notify(l -> l.onWaypointReached(r.seq()));
            }
        } else if (payload instanceof Statustext t) {
            lastStatusText = t.text();
            notify(l -> l.onStatusText(t.severity().value(), t.text()));
        }
        if (!next.equals(s)) {
            state = next;
            DroneState published = next;
            notify(l -> l.onState(published));
        }
    }

    private void notify(Consumer<DroneListener> call) {
        for (DroneListener l : listeners) {
            try {
                call.accept(l);
            } catch (RuntimeException e) {
                warnings.accept("listener of drone " + id + " failed: " + e);
            }
        }
    }

    /** The drone as its orders see it. */
    private final class Link implements DroneLink {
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
}
