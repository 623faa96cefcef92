package org.collisionsim.experiment;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.CompletionStage;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeoutException;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import java.util.function.Function;
import java.util.function.Supplier;
import java.util.random.RandomGenerator;
import java.util.regex.Pattern;
import org.collisionsim.clock.SimScheduler;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.Manoeuvre;
import org.collisionsim.geo.Geodesy;
import org.collisionsim.geo.Utm;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.mavlink.Action;
import org.collisionsim.mavlink.CommandResult;
import org.collisionsim.mavlink.CopterMode;
import org.collisionsim.mavlink.Drone;
import org.collisionsim.mavlink.DroneState;
import org.collisionsim.mission.MissionItem;
import org.collisionsim.api.Datagram;
import org.collisionsim.api.DroneContext;
import org.collisionsim.api.DroneProtocol;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.OrderOutcome;
import org.collisionsim.api.OwnState;
import org.collisionsim.api.ProtocolView;
import org.collisionsim.api.Radio;
import org.collisionsim.api.Timer;
import org.collisionsim.api.Waypoint;

/**
 * What the engine gives a plug-in on one drone ({@link DroneContext}): its telemetry, timers and order outcomes,
 * its radio. Every callback runs on the run's event loop, one at a time: one that would start inside another (an
 * order refused at once, say) is queued at the same instant instead. The first callback that throws fails the
 * plug-in on this drone: it is reported once and gets no callback after; if it had given the drone orders, the
 * engine puts the drone back on its mission ({@link MissionRecovery}). Only its figures are still asked of it, for
 * the results. A view that throws is no failure: drawing is no reason to stop a protocol. The plug-in sees only
 * the interface: nothing here reaches it but API types.
 */
final class PluginDrone implements DroneContext {

    /** The radio of a protocol that has none. */
    private static final Radio SILENT = new Radio() {
        @Override
        public boolean send(ByteBuffer payload) {
            return false;
        }

        @Override
        public boolean sendTo(int droneId, ByteBuffer payload) {
            return false;
        }

        @Override
        public List<Datagram> receive() {
            return List.of();
        }
    };

    /** Mixed with the run's seed and the drone's id for the protocol's random numbers, apart from the link's. */
    private static final long PROTOCOL_STREAM = 0x5DEECE66DL;
    /** An arrival: within this of the target (3-D, or in altitude), settled under this speed (SITL: docs/orders-notes.md). */
    private static final double ARRIVED_WITHIN_M = 1.0;
    private static final double SETTLED_MPS = 0.3;
    /** The bound on an arrival: this, plus per metre to go. */
    private static final double ARRIVAL_BASE_S = 30;
    private static final double FLY_S_PER_M = 1;
    private static final double CLIMB_S_PER_M = 2;
    /** What a climb in the mission asks at most (ArduCopter 3.5 limits it to PILOT_VELZ_MAX, 2.5 m/s by default). */
    private static final double CLIMB_LIMIT_MPS = 2.5;
    /** A climb hands the drone back to its mission this close to the altitude. */
    private static final double CLIMB_TOLERANCE_M = 0.3;
    private static final Duration ARRIVAL_POLL = Duration.ofMillis(100);
    private static final Pattern PLAIN_NAME = Pattern.compile("[A-Za-z0-9_-][A-Za-z0-9._-]*");

    private final Drone drone;
    private final PluginRun run;
    private final RandomGenerator random;
    private final Utm utm;
    /** The mission on the drone (an altitude change uploads it again), and its positional items as the API's. */
    private List<MissionItem> upload;
    private List<Waypoint> mission;
    private final int missionItems;
    private final SimScheduler scheduler;
    private final RadioMedium.DroneRadio radio;
    private final ExperimentListener listener;
    private final CallbackWatchdog watchdog;
    private final MissionRecovery recovery;
    private final String protocolName;
    /** Names the plug-in and the drone in the watchdog's verdict. */
    private final String label;
    /** Gets the one line saying why the plug-in failed here, once. */
    private final Consumer<String> onFailure;
    private final Set<ScheduledFuture<?>> timers = new HashSet<>();
    private boolean closed;
    private boolean failed;
    /** The one line saying why the plug-in stopped on this drone, "" while it runs. */
    private String failure = "";
    private boolean inCallback;
    private long testStartNanos = -1;
    /**
     * Set before the plug-in's testFinished, or when it fails: from then on its orders are refused (the engine lands
     * the drone, or puts it back on its mission).
     */
    private boolean ordersClosed;
    /** It gave an order: the drone may be out of its mission (stopped, aside, slower) when it fails. */
    private boolean ordered;
    /** The protocol's last order took the drone out of its mission (stop, go-to, velocity) and none put it back. */
    private boolean outOfMission;
    /** The horizontal speed its mission is flown at: planned, then what it last set. */
    private double missionSpeedMps;
    /** The manoeuvre whose arrival is awaited, null when none is: the next order ends it. */
    private Arrival awaited;
    /** Its view threw once: said then, not at every snapshot. */
    private boolean viewThrew;
    /**
     * The last order given: the next starts once it has ended. Orders are chains (AUTO then release control; take
     * control then LOITER): a resume and a stop given in one step would otherwise interleave and end in LOITER
     * without throttle, sinking.
     */
    private CompletableFuture<CommandResult> lastOrder = CompletableFuture.completedFuture(CommandResult.OK);
    /** Set by the start callback once the factory made it; null before, or when that failed. */
    DroneProtocol instance;
    /** What the protocol answered after its latest callback: its state changes in its callbacks only. */
    private boolean holding;
    private boolean emergencyLanded;

    /** @param radio null for a protocol without one */
    PluginDrone(Drone drone, PluginRun run, List<MissionItem> upload, Utm utm, SimScheduler scheduler,
                RadioMedium.DroneRadio radio, ExperimentListener listener, CallbackWatchdog watchdog,
                MissionRecovery recovery, String protocolName, Consumer<String> onFailure) {
        this.drone = drone;
        this.run = run;
        // a golden-ratio step per id keeps the drones' streams apart for any seed
        this.random = new SplittableRandom(run.seed() ^ PROTOCOL_STREAM ^ (0x9E3779B97F4A7C15L * drone.id()));
        this.utm = utm;
        this.scheduler = scheduler;
        this.radio = radio;
        this.listener = listener;
        this.watchdog = watchdog;
        this.recovery = recovery;
        this.protocolName = protocolName;
        this.label = "protocol " + protocolName + " on drone " + drone.id();
        this.onFailure = onFailure;
        this.missionItems = upload.size();
        this.missionSpeedMps = run.plannedSpeedsMps().getOrDefault(drone.id(), Double.NaN);
        uploaded(upload);
    }

    private void uploaded(List<MissionItem> items) {
        upload = List.copyOf(items);
        List<Waypoint> route = new ArrayList<>();
        for (int seq = 0; seq < items.size(); seq++) {
            MissionItem item = items.get(seq);
            if (item.isPositional()) {
                route.add(new Waypoint(seq, item.position(), utm.toUtm(item.position())));
            }
        }
        mission = List.copyOf(route);
    }

    /** Runs a callback of the plug-in, then notes its answers to the experiment's questions. */
    void call(String what, Runnable callback) {
        query(what, () -> {
            callback.run();
            return null;
        }, null);
    }

    /** Runs a question (or callback) of the plug-in's; the fallback when it has failed, or fails now. */
    <T> T query(String what, Supplier<T> question, T fallback) {
        return invoke(what, question, fallback, false);
    }

    /** As {@link #query}; {@code evenIfFailed}: asked of a failed plug-in too (its figures, for the results). */
    private <T> T invoke(String what, Supplier<T> question, T fallback, boolean evenIfFailed) {
        if ((failed && !evenIfFailed) || watchdog.verdict() != null) {
            return fallback; // a run the watchdog voided calls no plug-in again: it lands and ends
        }
        if (inCallback) {
            // one callback at a time: this one runs right after the current one, at the same instant
            scheduler.execute(() -> invoke(what, question, fallback, evenIfFailed));
            return fallback;
        }
        inCallback = true;
        watchdog.enter(label + ", in " + what);
        try {
            T answer = question.get();
            DroneProtocol p = instance;
            if (p != null && !failed) {
                holding = p.holding();
                emergencyLanded = p.emergencyLanded();
            }
            return answer;
        } catch (RuntimeException | Error e) {
            fail("threw " + e + " in " + what);
            return fallback;
        } finally {
            watchdog.exit();
            inCallback = false;
        }
    }

    /**
     * What the protocol counted on this drone, asked of a failed protocol too: what it gathered before it failed is
     * kept. One that throws (or answers null) reports nothing.
     */
    DroneStats stats(long untilNanos) {
        DroneStats s = invoke("stats", () -> instance == null ? DroneStats.NONE : instance.stats(untilNanos),
                DroneStats.NONE, true);
        return s == null ? DroneStats.NONE : s;
    }

    /** What the protocol shows of the drone now; a view that throws (or is null) is shown empty, said once. */
    ProtocolView view(long nowNanos) {
        return look("view", p -> p.view(nowNanos));
    }

    /** Its state and the drone it deals with, nothing to draw ({@link DroneProtocol#status}); as {@link #view}. */
    ProtocolView status(long nowNanos) {
        return look("status", p -> p.status(nowNanos));
    }

    private ProtocolView look(String what, Function<DroneProtocol, ProtocolView> ask) {
        return query(what, () -> {
            DroneProtocol p = instance;
            if (p == null) {
                return ProtocolView.NONE;
            }
            try {
                ProtocolView v = ask.apply(p);
                return v == null || v.state() == null ? ProtocolView.NONE : v;
            } catch (RuntimeException | Error e) {
                if (!viewThrew) {
                    viewThrew = true;
                    // "view" for status too: by default it is the view, the method a plug-in writes
                    log("protocol " + protocolName + " threw " + e + " in view; its view is shown empty when it "
                            + "throws (said once), the protocol runs on");
                }
                return ProtocolView.NONE;
            }
        }, ProtocolView.NONE);
    }

    boolean failed() {
        return failed;
    }

    String failure() {
        return failure;
    }

    void failedBecause(String line) {
        failure = line;
    }

    private void fail(String why) {
        if (failed) {
            // only its figures are asked of a failed protocol
            failure = failure + "; then it " + why + ", so it reports no figures";
            log("protocol " + protocolName + " " + why + " after it failed; it reports no figures");
            return;
        }
        failed = true;
        endAwaited("the protocol failed");
        boolean testUnderWay = testStartNanos >= 0 && !ordersClosed;
        ordersClosed = true; // what it queued is not sent: the drone is the engine's now
        onFailure.accept(why);
        if (ordered && testUnderWay) {
            recover();
        }
    }

    /** After the orders it had given (they end first), the drone goes back on its mission, or lands. */
    private void recover() {
        CompletableFuture<String> back = lastOrder.handle((r, t) -> null).thenCompose(x -> recovery.start());
        lastOrder = back.handle((line, t) -> CommandResult.OK);
        back.whenComplete((line, t) -> {
            String what = t == null ? line : "the engine could not put it back on its mission: " + t;
            failure = failure + "; " + what;
            log(what);
        });
    }

    /** Whether the protocol holds the drone out of its mission, as of its latest callback. */
    boolean holding() {
        return !failed && holding;
    }

    boolean emergencyLanded() {
        return emergencyLanded;
    }

    long radioSent() {
        return radio == null ? 0 : radio.sent();
    }

    /** The drone's position now (UTM, relative altitude), or null before its first fix: the radio's stamp. */
    static Supplier<UtmPoint> position(Drone drone, Utm utm) {
        return () -> {
            DroneState s = drone.state();
            return s.hasPosition() ? utm.toUtm(s.relativePosition()) : null;
        };
    }

    @Override
    public int droneId() {
        return drone.id();
    }

    @Override
    public int droneCount() {
        return run.droneCount();
    }

    @Override
    public double plannedSpeedMps() {
        return run.plannedSpeedsMps().getOrDefault(drone.id(), Double.NaN);
    }

    @Override
    public RandomGenerator random() {
        return random;
    }

    @Override
    public Path resultFile(String fileName) {
        if (!PLAIN_NAME.matcher(fileName).matches()) {
            throw new IllegalArgumentException("not a plain file name: '" + fileName + "'");
        }
        if (run.outDir() == null) {
            throw new IllegalStateException("this run keeps no results");
        }
        Path dir = run.outDir().resolve("protocol-files").resolve("drone-" + drone.id());
        try {
            Files.createDirectories(dir);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot make " + dir + ": " + e.getMessage(), e);
        }
        return dir.resolve(fileName);
    }

    /** The drone landed and disarmed during the test: the protocol's hook. */
    void landed() {
        if (instance != null) {
            call("landed", () -> instance.landed());
        }
    }

    @Override
    public long nowNanos() {
        return scheduler.clock().nanos();
    }

    @Override
    public long testStartNanos() {
        return testStartNanos;
    }

    /** The experiment's instant, set before the testStarted callback is queued. */
    void testStarted(long simNanos) {
        testStartNanos = simNanos;
    }

    @Override
    public OwnState state() {
        DroneState s = drone.state();
        GeoPoint p = s.hasPosition() ? s.relativePosition() : null;
        return new OwnState(s.positionNanos(), p, p == null ? null : utm.toUtm(p), s.groundSpeedMps(),
                -s.velocityDownMps(), s.headingDeg(), s.mode().name(), s.armed(), s.currentWaypoint());
    }

    @Override
    public List<Waypoint> mission() {
        return mission;
    }

    @Override
    public int missionItems() {
        return missionItems;
    }

    @Override
    public Radio radio() {
        return radio == null ? SILENT : radio;
    }

    @Override
    public Timer every(Duration period, Runnable task) {
        return track(scheduler.every(period, () -> fired(task)));
    }

    @Override
    public Timer after(Duration delay, Runnable task) {
        return track(scheduler.after(delay, () -> fired(task)));
    }

    private void fired(Runnable task) {
        if (!closed) {
            call("timer", task);
        }
    }

    private Timer track(ScheduledFuture<?> f) {
        timers.removeIf(ScheduledFuture::isDone); // one-shot timers that ran
        timers.add(f);
        if (closed) {
            f.cancel(false);
        }
        return () -> {
            f.cancel(false);
            timers.remove(f);
        };
    }

    @Override
    public CompletionStage<OrderOutcome> stop() {
        return outcome(() -> {
            outOfMission = true;
            return drone.action().stop();
        });
    }

    @Override
    public CompletionStage<OrderOutcome> moveTo(GeoPoint target) {
        // A guided go-to is only obeyed in GUIDED; a stopped drone is in LOITER.
        return outcome(() -> {
            outOfMission = true;
            return drone.action().setMode(CopterMode.GUIDED)
                    .thenCompose(r -> r.ok() ? drone.action().moveTo(target) : CompletableFuture.completedFuture(r));
        });
    }

    @Override
    public Manoeuvre flyTo(GeoPoint target) {
        DroneState s = drone.state();
        double distanceM = s.hasPosition()
                ? Geodesy.distance3dM(s.relativePosition(), target) : 0;
        CompletionStage<OrderOutcome> accepted = moveTo(target);
        return awaitArrival("fly to " + target, accepted, CompletableFuture.completedFuture(CommandResult.OK),
                secondsToNanos(ARRIVAL_BASE_S + distanceM * FLY_S_PER_M), () -> {
                    DroneState now = drone.state();
                    return now.hasPosition()
                            && Geodesy.distance3dM(now.relativePosition(), target)
                            <= ARRIVED_WITHIN_M
                            && now.groundSpeedMps() < SETTLED_MPS && Math.abs(now.velocityDownMps()) < SETTLED_MPS;
                });
    }

    @Override
    public Manoeuvre changeAltitude(double altitudeM) {
        DroneState s = drone.state();
        int current = Math.max(1, s.currentWaypoint());
        List<MissionItem> edited = new ArrayList<>(upload);
        int changed = 0;
        for (int seq = current; seq < edited.size(); seq++) {
            MissionItem item = edited.get(seq);
            if (item.isPositional() && item.command() == MissionItem.CMD_NAV_WAYPOINT
                    && item.frame() == MissionItem.FRAME_GLOBAL_RELATIVE_ALT) {
                edited.set(seq, item.withAltM(altitudeM));
                changed++;
            }
        }
        if (changed == 0 || !edited.get(current).isPositional() || !Double.isFinite(altitudeM) || altitudeM <= 0) {
            String why = !Double.isFinite(altitudeM) || altitudeM <= 0 ? "altitude " + altitudeM + " m"
                    : "no waypoint left in the mission from item " + current;
            CompletionStage<OrderOutcome> no = refusedNow(why);
            return Manoeuvre.of(no, no); // nothing was sent: nothing to await, nothing superseded
        }
        GeoPoint towards = edited.get(current).position();
        CompletableFuture<CommandResult> back = new CompletableFuture<>();
        CompletionStage<OrderOutcome> accepted = outcome(() -> drone.mission().upload(edited).thenCompose(r -> {
            if (!r.ok()) {
                back.complete(r);
                return CompletableFuture.completedFuture(r);
            }
            uploaded(edited);
            // the protocol's orders say, not the mode: in GUIDED for a climb, it is still on its mission
            if (outOfMission) {
                back.complete(CommandResult.OK); // it flies at the altitude once it resumes
                return CompletableFuture.completedFuture(r);
            }
            Action.Climb climb = drone.action().climbInMission(altitudeM, towards, missionSpeedMps,
                    CLIMB_LIMIT_MPS, CLIMB_TOLERANCE_M);
            climb.resumed().whenComplete((x, t) -> back.complete(t == null ? x : CommandResult.FAILED));
            return climb.started();
        }));
        double climbM = Math.abs(altitudeM - s.relativeAltM());
        return awaitArrival("altitude " + altitudeM + " m", accepted, back,
                secondsToNanos(ARRIVAL_BASE_S + climbM * CLIMB_S_PER_M), () -> {
                    DroneState now = drone.state();
                    return now.mode() == CopterMode.AUTO && Math.abs(now.relativeAltM() - altitudeM)
                            <= ARRIVED_WITHIN_M;
                });
    }

    @Override
    public CompletionStage<OrderOutcome> setCurrentWaypoint(int seq) {
        if (seq == 0 || mission.stream().noneMatch(w -> w.seq() == seq)) {
            return refusedNow("no waypoint " + seq + " in the mission");
        }
        return outcome(() -> drone.action().setCurrentWaypoint(seq));
    }

    @Override
    public CompletionStage<OrderOutcome> setVelocity(double northMps, double eastMps, double upMps) {
        if (!Double.isFinite(northMps) || !Double.isFinite(eastMps) || !Double.isFinite(upMps)) {
            return refusedNow("velocity " + northMps + ", " + eastMps + ", " + upMps + " m/s");
        }
        return outcome(() -> {
            outOfMission = true;
            return drone.action().setMode(CopterMode.GUIDED).thenCompose(r -> r.ok()
                    ? drone.action().holdVelocity(northMps, eastMps, upMps) : CompletableFuture.completedFuture(r));
        });
    }

    @Override
    public CompletionStage<OrderOutcome> resumeMission() {
        // AUTO refused: the drone keeps hovering under control, and the experiment's stall check ends the run
        return outcome(() -> {
            outOfMission = false;
            return drone.action().resumeMission();
        });
    }

    @Override
    public CompletionStage<OrderOutcome> setSpeed(double speedMps) {
        return outcome(() -> drone.action().setSpeed(speedMps).thenApply(r -> {
            if (r.ok()) {
                missionSpeedMps = speedMps;
            }
            return r;
        }));
    }

    @Override
    public CompletionStage<OrderOutcome> land() {
        return outcome(drone.action()::land);
    }

    /** From now on every order is refused: the test is over (or stopped on a collision). */
    void closeOrders() {
        ordersClosed = true;
        endAwaited("the test ended first");
    }

    /**
     * A manoeuvre: its acceptance, then its arrival, which needs {@code leg} to succeed (the order's own end, for a
     * climb the return to the mission) and then {@code there}, checked every 0.1 s of simulated time until
     * {@code boundNanos}. The next order ends it.
     */
    private Manoeuvre awaitArrival(String what, CompletionStage<OrderOutcome> accepted,
                                   CompletableFuture<CommandResult> leg, long boundNanos, BooleanSupplier there) {
        Arrival a = new Arrival(what);
        awaited = a;
        long deadline = nowNanos() + boundNanos;
        accepted.whenComplete((o, t) -> {
            if (o == null || !o.done()) {
                a.end(new OrderOutcome(OrderOutcome.Status.REFUSED, "the order was not accepted: " + o));
            }
        });
        leg.whenComplete((r, t) -> {
            if (r != CommandResult.OK) {
                a.end(new OrderOutcome(OrderOutcome.Status.REFUSED, r == CommandResult.FAILED
                        ? "another order came first" : String.valueOf(r)));
                return;
            }
            a.poll = scheduler.every(ARRIVAL_POLL, () -> {
                if (there.getAsBoolean()) {
                    a.end(OrderOutcome.DONE);
                } else if (nowNanos() >= deadline) {
                    a.end(new OrderOutcome(OrderOutcome.Status.TIMED_OUT, "not there after "
                            + Math.round(boundNanos / 1e9) + " s"));
                }
            });
        });
        return Manoeuvre.of(accepted, guarded(a.arrived));
    }

    private void endAwaited(String why) {
        if (awaited != null) {
            awaited.end(new OrderOutcome(OrderOutcome.Status.REFUSED, why));
        }
    }

    /** An awaited arrival; ended once, told as a callback. */
    private final class Arrival {
        private final String what;
        private final CompletableFuture<OrderOutcome> arrived = new CompletableFuture<>();
        private ScheduledFuture<?> poll;
        private boolean ended;

        Arrival(String what) {
            this.what = what;
        }

        void end(OrderOutcome o) {
            if (ended) {
                return;
            }
            ended = true;
            if (poll != null) {
                poll.cancel(false);
            }
            if (awaited == this) {
                awaited = null;
            }
            if (!o.done()) {
                log(what + ": not arrived, " + o);
            }
            call("arrival", () -> arrived.complete(o));
        }
    }

    private static long secondsToNanos(double s) {
        return Math.round(s * 1e9);
    }

    /** Refused without a word to the drone, told at once as a callback. */
    private CompletionStage<OrderOutcome> refusedNow(String why) {
        CompletableFuture<OrderOutcome> out = new CompletableFuture<>();
        scheduler.execute(() -> call("order outcome", () -> out.complete(
                new OrderOutcome(OrderOutcome.Status.REFUSED, why))));
        return guarded(out);
    }

    /** What the plug-in chains on it runs inside the callback, but a future keeps a throw to itself. */
    private <T> CompletionStage<T> guarded(CompletableFuture<T> f) {
        return new GuardedStage<>(f, t -> {
            if (!failed) {
                fail("threw " + t + " in an order's outcome");
            }
        });
    }

    /**
     * The order's end, told as a callback: what the plug-in chains on it runs there, guarded. After the test no
     * order goes out: a stop or resume then would fight the engine's landing.
     */
    private CompletionStage<OrderOutcome> outcome(Supplier<CompletableFuture<CommandResult>> send) {
        ordered = true;
        endAwaited("another order came first");
        CompletableFuture<OrderOutcome> out = new CompletableFuture<>();
        CompletableFuture<CommandResult> order = lastOrder.handle((r, t) -> null).thenCompose(x -> ordersClosed
                ? CompletableFuture.completedFuture(CommandResult.DENIED) : send.get());
        lastOrder = order;
        order.whenComplete((r, t) -> {
            OrderOutcome o = outcome(r, t);
            call("order outcome", () -> out.complete(o));
        });
        return guarded(out);
    }

    static OrderOutcome outcome(CommandResult r, Throwable t) {
        if (t != null) {
            Throwable cause = t instanceof CompletionException && t.getCause() != null ? t.getCause() : t;
            return new OrderOutcome(cause instanceof TimeoutException ? OrderOutcome.Status.TIMED_OUT
                    : OrderOutcome.Status.REFUSED, cause.toString());
        }
        return switch (r) {
            case OK -> OrderOutcome.DONE;
            case TIMEOUT, LINK_LOST -> new OrderOutcome(OrderOutcome.Status.TIMED_OUT, r.name());
            default -> new OrderOutcome(OrderOutcome.Status.REFUSED, r.name());
        };
    }

    @Override
    public UtmPoint toUtm(GeoPoint p) {
        return utm.toUtm(p);
    }

    @Override
    public GeoPoint toGeo(UtmPoint p) {
        return utm.toGeo(p);
    }

    @Override
    public void log(String message) {
        listener.event("drone " + drone.id() + ": " + message, scheduler.clock().seconds());
    }

    /** After the last callback: no more timers, nothing more on the air. */
    void close() {
        closed = true;
        if (awaited != null && awaited.poll != null) {
            awaited.poll.cancel(false);
        }
        timers.forEach(f -> f.cancel(false));
        timers.clear();
        if (radio != null) {
            radio.close();
        }
    }
}
