package org.collisionsim.mavlink;

import io.dronefleet.mavlink.common.MavParamType;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionSetCurrent;
import io.dronefleet.mavlink.common.ParamSet;
import io.dronefleet.mavlink.common.ParamValue;
import io.dronefleet.mavlink.common.MavFrame;
import io.dronefleet.mavlink.common.RcChannelsOverride;
import io.dronefleet.mavlink.common.SetPositionTargetLocalNed;
import io.dronefleet.mavlink.util.EnumValue;
import java.util.ArrayDeque;
import java.util.Queue;
import java.util.concurrent.CompletableFuture;
import java.util.function.Consumer;
import java.util.function.Function;
import java.util.function.Supplier;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.clock.SimClock;
import org.collisionsim.geo.Geodesy;
import org.collisionsim.mission.MissionItem;

/**
 * One drone's orders (SPEC §5): parameters, modes, arming, take-off, speed, the current waypoint, the throttle
 * override, guided go-to and velocity, landing, and the composites made of them (a climb within the mission). Each
 * order is queued and run by the drone's
 * {@link CommandTracker} one at a time, with its timeouts and re-sends; its future completes on the event loop.
 */
public final class Action {

    private static final int RC_THROTTLE_MID = 1500;
    private static final long OVERRIDE_PERIOD_NANOS = 500_000_000L;
    /** Above this, or climbing faster than that, the drone has left the ground (a take-off under way). */
    private static final double AIRBORNE_M = 0.1;
    private static final double CLIMBING_MPS = 0.2;
    /** SET_POSITION_TARGET_LOCAL_NED type_mask: only vx, vy, vz are used (measured on 3.5.7, docs/orders-notes.md). */
    private static final int VELOCITY_ONLY_MASK = 0x0DC7;
    /** ArduCopter drops a velocity target after 3 s: a held one is repeated well within that. */
    private static final long VELOCITY_PERIOD_NANOS = 1_000_000_000L;
    /** A climb re-aims its velocity this often: its vertical part eases off near the altitude. */
    private static final long CLIMB_PERIOD_NANOS = 250_000_000L;

    private final int id;
    private final SimClock clock;
    private final MavControllerConfig config;
    private final DroneLink link;
    private final Telemetry telemetry;
    private final CommandTracker tracker;
    private final Consumer<String> warnings;
    private final Queue<Order<?>> requested = new ArrayDeque<>();
    private boolean overrideActive;
    private long lastOverrideNanos = Long.MIN_VALUE / 2; // "long ago", without overflow in now - last
    /** LAND orders so far: a composite stops at its next step once one more has been given. */
    private int landOrders;
    /** Set by the first LAND: no later order may take the drone out of it (a stop's LOITER queued behind). */
    private boolean landing;
    /** Orders submitted so far: a held velocity or climb ends with the next order given after it. */
    private long submitted;
    /** The velocity repeated while held, null when none is. */
    private Velocity heldVelocity;
    private long lastVelocityNanos;
    /** The climb under way within the mission, null when none is. */
    private Climb climb;

    Action(int id, SimClock clock, MavControllerConfig config, DroneLink link, Telemetry telemetry,
           CommandTracker tracker, Consumer<String> warnings) {
        this.id = id;
        this.clock = clock;
        this.config = config;
        this.link = link;
        this.telemetry = telemetry;
        this.tracker = tracker;
        this.warnings = warnings;
    }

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
                warnings.accept("drone " + id + " refused to arm (" + r + "): " + telemetry.lastStatusText());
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
        return submit(order).thenApply(r -> {
            DroneState s = telemetry.state();
            return r == CommandResult.FAILED && order.resent()
                    && (s.relativeAltM() > AIRBORNE_M || -s.velocityDownMps() > CLIMBING_MPS) ? CommandResult.OK : r;
        });
    }

    /** DO_CHANGE_SPEED: ground speed (type 1), throttle unchanged (-1). */
    public CompletableFuture<CommandResult> setSpeed(double speedMps) {
        return submit(new CommandOrder("speed", CommandOrder.CMD_DO_CHANGE_SPEED, 1, (float) speedMps, -1));
    }

    public CompletableFuture<CommandResult> setCurrentWaypoint(int seq) {
        return submit(new ReplyOrder("current waypoint " + seq, l -> {
            telemetry.currentOrdered(seq);
            return MissionSetCurrent.builder()
                    .targetSystem(l.targetSystem())
                    .targetComponent(l.targetComponent())
                    .seq(seq)
                    .build();
        },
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

    /** Guided go-to (the drone must be in GUIDED): MISSION_ITEM with current = 2, answered by MISSION_ACK. */
    public CompletableFuture<CommandResult> moveTo(GeoPoint targetRelAlt) {
        MissionItem item = MissionItem.waypoint(targetRelAlt);
        return submit(new ReplyOrder("move to " + targetRelAlt,
                l -> MissionMessages.toItem(item, 0, MissionMessages.CURRENT_GUIDED_GOTO, l), Action::missionAck));
    }

    /**
     * Velocity in GUIDED (the drone must be in it): SET_POSITION_TARGET_LOCAL_NED, velocity only, no answer; repeated
     * every second of simulated time until the next order, since ArduCopter drops it after 3 s.
     */
    public CompletableFuture<CommandResult> holdVelocity(double northMps, double eastMps, double upMps) {
        long mine = submitted + 1; // what submitted will be once this is queued
        return submit(ReplyOrder.unanswered("velocity", l -> {
            // only if no order was given after it, once it goes out
            heldVelocity = submitted == mine ? new Velocity(northMps, eastMps, upMps) : null;
            lastVelocityNanos = clock.nanos();
            return velocity(northMps, eastMps, upMps);
        }));
    }

    /**
     * Climb (or descend) to {@code altitudeM} within the mission (SPEC §5; docs/orders-notes.md: 3.5.7 flies a
     * re-uploaded leg only from its start and refuses DO_CHANGE_ALTITUDE): GUIDED, then a velocity aimed at
     * {@code towards} at {@code horizontalMps} with the vertical part at most {@code maxUpMps} (easing off within a
     * few metres), re-aimed four times a second; once within {@code toleranceM} of the altitude, AUTO again, which
     * flies on to the current item (the caller has uploaded it at the new altitude). The returned climb's
     * {@code started} is GUIDED's answer; its {@code resumed} completes with AUTO's, or FAILED if another order came
     * first.
     */
    public Climb climbInMission(double altitudeM, GeoPoint towards, double horizontalMps, double maxUpMps,
                                double toleranceM) {
        long mine = submitted + 1;
        Climb c = new Climb(altitudeM, towards, horizontalMps, maxUpMps, toleranceM);
        c.started = setMode(CopterMode.GUIDED).thenApply(r -> {
            if (r.ok() && submitted == mine) {
                climb = c;
                c.aimedNanos = Long.MIN_VALUE / 2; // aimed at the next tick
            } else {
                c.resumed.complete(r.ok() ? CommandResult.FAILED : r);
            }
            return r;
        });
        return c;
    }

    private record Velocity(double northMps, double eastMps, double upMps) {
    }

    /**
     * A climb within the mission, as {@link #climbInMission} started it. {@code started}: GUIDED's answer;
     * {@code resumed}: AUTO's at the altitude, or FAILED when another order ended the climb first.
     */
    public static final class Climb {
        private final double altitudeM;
        private final GeoPoint towards;
        private final double horizontalMps;
        private final double maxUpMps;
        private final double toleranceM;
        private CompletableFuture<CommandResult> started;
        private final CompletableFuture<CommandResult> resumed = new CompletableFuture<>();
        private long aimedNanos;

        private Climb(double altitudeM, GeoPoint towards, double horizontalMps, double maxUpMps, double toleranceM) {
            this.altitudeM = altitudeM;
            this.towards = towards;
            this.horizontalMps = horizontalMps;
            this.maxUpMps = maxUpMps;
            this.toleranceM = toleranceM;
        }

        public CompletableFuture<CommandResult> started() {
            return started;
        }

        public CompletableFuture<CommandResult> resumed() {
            return resumed;
        }
    }

    /**
     * LAND, final: the orders queued before it are cancelled, every later order but LAND fails as DENIED, and
     * composites begun before it send none of their remaining steps, so that an order chain under way (take
     * control, then LOITER; a start sequence's AUTO) cannot undo it.
     */
    public CompletableFuture<CommandResult> land() {
        landing = true;
        landOrders++;
        return setMode(CopterMode.LAND);
    }

    // ---------------------------------------------------------------- composites (SPEC §5)

    public CompletableFuture<CommandResult> takeOffSequence(double altitudeM) {
        int lands = landOrders;
        return setMode(CopterMode.GUIDED)
                .thenCompose(next(lands, this::arm))
                .thenCompose(next(lands, () -> takeOff(altitudeM)));
    }

    public CompletableFuture<CommandResult> startMission(double speedMps, int firstSeq) {
        int lands = landOrders;
        return setSpeed(speedMps)
                .thenCompose(next(lands, () -> setCurrentWaypoint(firstSeq)))
                .thenCompose(next(lands, () -> setMode(CopterMode.AUTO)));
    }

    /**
     * Back to the mission: AUTO first, then the throttle override released. Released in LOITER, even for a moment,
     * the drone would sink (no throttle); if AUTO is refused it keeps hovering under control.
     */
    public CompletableFuture<CommandResult> resumeMission() {
        return setMode(CopterMode.AUTO)
                .thenCompose(r -> r.ok() ? releaseControl() : CompletableFuture.completedFuture(r));
    }

    public CompletableFuture<CommandResult> stop() {
        int lands = landOrders;
        return takeControl().thenCompose(next(lands, () -> setMode(CopterMode.LOITER)));
    }

    /** LAND orders so far: what a composite begun now compares against in {@link #next}. */
    int landOrders() {
        return landOrders;
    }

    /**
     * A composite's next step: sent if the previous one succeeded and no LAND was ordered since the composite
     * began (a run aborting mid-start must not see AUTO sent after its LAND); FAILED if one was.
     */
    Function<CommandResult, CompletableFuture<CommandResult>> next(int landsAtStart,
            Supplier<CompletableFuture<CommandResult>> step) {
        return r -> !r.ok() ? done(r) : landOrders != landsAtStart ? done(CommandResult.FAILED) : step.get();
    }

    static CompletableFuture<CommandResult> done(CommandResult r) {
        return CompletableFuture.completedFuture(r);
    }

    <T> CompletableFuture<T> submit(Order<T> order) {
        submitted++;
        // a held velocity or a climb lasts until the next order
        heldVelocity = null;
        if (climb != null) {
            climb.resumed.complete(CommandResult.FAILED);
            climb = null;
        }
        requested.add(order);
        return order.future;
    }

    static CommandResult missionAck(Object m) {
        return m instanceof MissionAck ack ? MavResults.fromMissionResult(ack.type().value()) : null;
    }

    /** Hands the orders given since the last call to the tracker; LAND cancels the queued ones first. */
    void drain() {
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

    /** The throttle override and a held velocity, repeated while on (ArduCopter drops them); a climb re-aimed. */
    void tick(long nowNanos) {
        if (overrideActive && nowNanos - lastOverrideNanos >= OVERRIDE_PERIOD_NANOS) {
            lastOverrideNanos = nowNanos;
            link.send(rcOverride(RC_THROTTLE_MID));
        }
        if (heldVelocity != null && nowNanos - lastVelocityNanos >= VELOCITY_PERIOD_NANOS) {
            lastVelocityNanos = nowNanos;
            link.send(velocity(heldVelocity.northMps(), heldVelocity.eastMps(), heldVelocity.upMps()));
        }
        if (climb != null && nowNanos - climb.aimedNanos >= CLIMB_PERIOD_NANOS) {
            climb.aimedNanos = nowNanos;
            aim(climb);
        }
    }

    /** The climb's next velocity, or, at the altitude, AUTO. */
    private void aim(Climb c) {
        DroneState s = telemetry.state();
        double errorM = c.altitudeM - s.relativeAltM();
        if (Math.abs(errorM) <= c.toleranceM) {
            climb = null;
            setMode(CopterMode.AUTO).whenComplete((r, t) -> c.resumed.complete(t == null ? r : CommandResult.FAILED));
            return;
        }
        // one metre per second per metre left: the vertical speed eases off over the last metres, no overshoot
        double upMps = Math.max(-c.maxUpMps, Math.min(c.maxUpMps, errorM));
        double distanceM = Geodesy.horizontalDistanceM(s.position(), c.towards);
        double bearing = Math.toRadians(Geodesy.bearingDeg(s.position(), c.towards));
        // slowing down over the last two seconds before the waypoint rather than overflying it
        double speedMps = Math.min(c.horizontalMps, distanceM / 2);
        link.send(velocity(speedMps * Math.cos(bearing), speedMps * Math.sin(bearing), upMps));
    }

    private SetPositionTargetLocalNed velocity(double northMps, double eastMps, double upMps) {
        return SetPositionTargetLocalNed.builder()
                .targetSystem(link.targetSystem())
                .targetComponent(link.targetComponent())
                .coordinateFrame(MavFrame.MAV_FRAME_LOCAL_NED)
                .typeMask(EnumValue.create(VELOCITY_ONLY_MASK))
                .vx((float) northMps)
                .vy((float) eastMps)
                .vz((float) -upMps) // NED: down is positive
                .build();
    }

    private static <T> void refuse(Order<T> o) {
        o.future.complete(o.failure(CommandResult.DENIED));
    }

    /**
     * Switched when the order goes out, in queue order: a resume (AUTO, release) followed at once by a stop (take
     * control, LOITER) must end under control, not in LOITER without throttle, sinking.
     */
    private RcChannelsOverride override(boolean active) {
        overrideActive = active;
        return rcOverride(active ? RC_THROTTLE_MID : 0);
    }

    private RcChannelsOverride rcOverride(int throttle) {
        // 0 on the other channels gives them back to the (absent) radio
        return RcChannelsOverride.builder()
                .targetSystem(link.targetSystem())
                .targetComponent(link.targetComponent())
                .chan3Raw(throttle)
                .build();
    }

    private static boolean sameFloat(float a, float b) {
        return Math.abs(a - b) <= 1e-6 * Math.max(1, Math.abs(b));
    }
}
