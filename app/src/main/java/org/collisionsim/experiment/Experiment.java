package org.collisionsim.experiment;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.SplittableRandom;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ScheduledFuture;
import java.util.function.Function;
import java.util.function.Predicate;
import java.util.function.Supplier;
import java.util.stream.Collectors;
import org.collisionsim.avoidance.CollisionCheck;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.clock.EventLoop;
import org.collisionsim.clock.SimClock;
import org.collisionsim.clock.SimScheduler;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.geo.Utm;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.mavlink.CommandResult;
import org.collisionsim.mavlink.Drone;
import org.collisionsim.mavlink.DroneState;
import org.collisionsim.mavlink.MavController;
import org.collisionsim.mission.Mission;
import org.collisionsim.mission.MissionItem;
import org.collisionsim.mission.Scenario;
import org.collisionsim.api.DroneStats;
import org.collisionsim.report.CollisionRecord;
import org.collisionsim.report.DroneResult;
import org.collisionsim.api.ProtocolView;
import org.collisionsim.report.ProtocolStates;
import org.collisionsim.report.ReportPaths;
import org.collisionsim.report.RunResult;
import org.collisionsim.report.Separations;
import org.collisionsim.vehicle.Vehicle;
import org.collisionsim.vehicle.VehicleBackend;

/**
 * One run of a scenario, headless, through the lifecycle of SPEC §3: boot the vehicles, wait for every GPS fix,
 * set up, take off, start the test, wait until every drone has landed, shut down. A drone that dies, refuses a
 * command after the controller's retries, or makes no progress aborts the run: the others land and the results
 * are still built. A protocol that fails on a drone does not: that drone flies on without it.
 */
public final class Experiment {

    /** Altitude fraction at which a take-off counts as done (SPEC §3). */
    private static final double TAKE_OFF_DONE = 0.95;
    /** A vehicle clock this far from the simulation clock makes the reported times wrong enough to say so. */
    private static final double CLOCK_RATE_TOLERANCE = 0.03;

    /** How often each drone's protocol state is sampled for protocol-states.csv (the replay's colours). */
    private static final Duration STATE_SAMPLE = Duration.ofMillis(200);

    /** Mixed into the seed for the start delays' stream, apart from the link's losses (the seed itself). */
    private static final long START_DELAY_STREAM = 0x5eed_57a7_de1a_0001L;

    /** Whether a collision stops the run (land everyone) or is only recorded (runs without avoidance). */
    public enum CollisionPolicy { STOP, RECORD }

    private final Scenario scenario;
    private final ExperimentConfig config;
    private final EventLoop loop;
    private final SimClock clock;
    private final SimScheduler scheduler;
    private final VehicleBackend backend;
    private final MavController controller;
    private final Avoidance avoidance;
    private final MediumConfig medium;
    private final CollisionCheck collisionCheck;
    private final CollisionPolicy collisionPolicy;
    private final ExperimentListener listener;
    private final RunControl control;
    private final Utm utm;

    private final Fleet fleet = new Fleet();
    private final List<CollisionRecord> collisions = new ArrayList<>();
    private final ProtocolStates states = new ProtocolStates();
    private final WaitGraph waits = new WaitGraph(STATE_SAMPLE.toNanos() / 1e9);
    /** Pairs already reported: a pair that stays close is one collision, not one per check. */
    private final Set<List<Integer>> collided = new HashSet<>();
    /** What went wrong without ending the run, in order: the results carry it (summary.json, summary.txt). */
    private final List<String> warnings = new ArrayList<>();
    private volatile Phase phase = Phase.CONFIGURING;
    private volatile long testStartNanos = -1;
    private List<Long> startDelays;

    public Experiment(Scenario scenario, ExperimentConfig config, EventLoop loop, VehicleBackend backend, MavController controller, Avoidance avoidance,
                      MediumConfig medium, CollisionPolicy collisionPolicy, ExperimentListener listener, RunControl control) {
        if (config.drones() < 1 || config.drones() > scenario.droneCount()) {
            throw new IllegalArgumentException("drones must be 1.." + scenario.droneCount());
        }
        this.scenario = scenario;
        this.config = config;
        this.loop = loop;
        this.clock = loop;
        this.scheduler = loop;
        this.backend = backend;
        this.controller = controller;
        this.avoidance = avoidance;
        this.medium = medium;
        this.collisionCheck = CollisionCheck.of(medium);
        this.collisionPolicy = collisionPolicy;
        this.listener = listener;
        this.control = control;
        this.utm = Utm.containing(scenario.mission(1).start());
        loop.onFailure(this::warn);
    }

    public Phase phase() {
        return phase;
    }

    /** Runs the whole lifecycle; never leaves a vehicle running, even when the run itself fails. */
    public RunResult run() {
        try {
            return lifecycle();
        } finally {
            shutDown();
        }
    }

    private RunResult lifecycle() {
        String abortReason = null;
        boolean interrupted = false;
        ScheduledFuture<?> collisionTask = null;
        ScheduledFuture<?> snapshotTask = null;
        ScheduledFuture<?> stateTask = null;
        try {
            listener.runStarted(info());
            if (listener.snapshotPeriodMs() > 0) {
                snapshotTask = scheduler.every(Duration.ofMillis(listener.snapshotPeriodMs()), this::emitSnapshot);
            }
            enter(Phase.STARTING);
            startVehicles();
            loop.resync(); // their processes took wall time to start, which the run's clock did not fly
            awaitAll("a usable GPS fix", config.bootTimeout(), r -> r.drone.telemetry().online() && r.drone.state().gpsReady());
            startAvoidance();
            event("every drone has a GPS fix; setting up missions");
            awaitCommands("setup", r -> r.drone.mission().setup(upload(r.mission), ExperimentConfig.HUGE_BATTERY_MAH));
            enter(Phase.READY_TO_FLY);
            awaitPermission(Phase.READY_TO_FLY);

            enter(Phase.TAKING_OFF);
            awaitCommands("take-off", r -> r.drone.action().takeOffSequence(r.mission.takeOffAltitudeM()));
            awaitAll("take-off altitude", config.takeOffTimeout(),
                    r -> r.drone.state().relativeAltM() >= TAKE_OFF_DONE * r.mission.takeOffAltitudeM());
            enter(Phase.READY_TO_BEGIN);
            awaitPermission(Phase.READY_TO_BEGIN);

            enter(Phase.TEST_IN_PROGRESS);
            testStartNanos = clock.nanos();
            fleet.forEach(r -> r.testStarted(testStartNanos));
            collisionTask = scheduler.every(medium.collisionCheckPeriod(), this::checkCollisions);
            stateTask = scheduler.every(STATE_SAMPLE, this::sampleStates);
            awaitCommands("start", r -> afterStartDelay(r, () -> r.drone.action().startMission(r.speedMps, 1)));
            fleet.forEach(r -> r.progressed(clock.nanos())); // waiting for its start is no stall
            // Only now: a protocol's stop must not race the start orders in the drone's queue (LOITER before
            // AUTO would leave it flying its mission while its protocol believes it holds still).
            avoidance.testStarted(testStartNanos);
            awaitLandings();
            enter(Phase.TEST_FINISHED);
        } catch (RunAbort e) {
            abortReason = e.getMessage();
            interrupted = e.interrupted;
            event((interrupted ? "interrupted: " : "aborting: ") + abortReason);
            landEveryone();
        } finally {
            if (collisionTask != null) {
                collisionTask.cancel(false);
            }
            if (snapshotTask != null) {
                snapshotTask.cancel(false);
            }
            if (stateTask != null) {
                stateTask.cancel(false);
            }
            avoidance.close();
            reportSlowVehicles();
            enter(Phase.SHUTTING_DOWN);
            if (snapshotTask != null) {
                emitSnapshot(); // the last picture: where and how every drone ended
            }
        }
        RunResult result = result(abortReason, interrupted);
        listener.finished(result);
        return result;
    }

    /** Waits in a ready phase until the run's control lets it go on (the desktop's buttons). */
    private void awaitPermission(Phase phase) throws RunAbort {
        while (!control.mayLeave(phase)) {
            checkVehiclesAlive();
            pause();
        }
    }

    /** The positions of a mission as uploaded, in order (home first): what the map and tracks.kml draw. */
    public static List<GeoPoint> route(Mission mission) {
        List<GeoPoint> route = new ArrayList<>();
        for (MissionItem item : upload(mission)) {
            if (item.isPositional()) {
                route.add(item.position());
            }
        }
        return route;
    }

    private RunInfo info() {
        Map<Integer, List<GeoPoint>> missions = new LinkedHashMap<>();
        Map<Integer, Double> speeds = new LinkedHashMap<>();
        for (int id = 1; id <= config.drones(); id++) {
            missions.put(id, route(scenario.mission(id)));
            speeds.put(id, scenario.speedMps(id));
        }
        return new RunInfo(scenario.name(), backend.name(), avoidance.name(), missions, speeds,
                collisionCheck.distanceM(), describe());
    }

    private void emitSnapshot() {
        long now = clock.nanos();
        List<DroneSnapshot> drones = new ArrayList<>();
        for (DroneNode r : fleet.stream().toList()) {
            DroneState s = r.drone.state();
            GeoPoint p = s.hasPosition() ? s.relativePosition() : null;
            drones.add(new DroneSnapshot(r.id, p, s.groundSpeedMps(), -s.velocityDownMps(), s.headingDeg(),
                    s.mode().name(), s.armed(), s.currentWaypoint(), r.lastMissionSeq + 2, r.waypointsReached(),
                    r.landed(), avoidance.view(r.id, now)));
        }
        listener.snapshot(new FleetSnapshot(now / 1e9, testStartNanos < 0 ? Double.NaN : testTimeS(now), phase,
                drones, collisions, new Separations(metres(collisionCheck.minimumSeparation()),
                        metres(collisionCheck.minimumHorizontalSeparation()),
                        metres(collisionCheck.minimumVerticalSeparation())),
                loop.isPaced() ? loop.pacing() : null));
    }

    /** Each drone's protocol state over the test, sampled as the desktop's map shows it (protocol-states.csv). */
    public Map<Integer, List<ProtocolStates.Change>> protocolStates() {
        return states.changes();
    }

    private void sampleStates() {
        long now = clock.nanos();
        List<WaitGraph.Sample> samples = new ArrayList<>();
        for (DroneNode r : fleet) {
            if (!r.landed()) {
                ProtocolView view = avoidance.status(r.id, now);
                states.observe(r.id, now / 1e9, view.state());
                samples.add(new WaitGraph.Sample(r.id, avoidance.isHolding(r.id), view.avoidingId(), view.state()));
            }
        }
        waits.sample(samples);
    }

    private void startAvoidance() throws RunAbort {
        try {
            avoidance.start(fleet);
        } catch (UncheckedIOException e) {
            throw new RunAbort("the protocol did not start: " + e.getCause().getMessage());
        }
    }

    private void startVehicles() throws RunAbort {
        for (int id = 1; id <= config.drones(); id++) {
            Mission m = scenario.mission(id);
            Vehicle v = backend.create(id, m.start(), m.startHeadingDeg(), controller.udpAddress());
            try {
                v.start();
            } catch (IOException e) {
                v.close();
                throw new RunAbort("drone " + id + " did not start: " + e.getMessage());
            } catch (RuntimeException e) {
                v.close(); // not in the fleet yet: nobody else would
                throw e;
            }
            Drone d = controller.attach(id, v.endpoint());
            DroneNode run = new DroneNode(id, m, scenario.speedMps(id), v, d, clock, utm, config.recordTracks(),
                    listener);
            d.telemetry().addListener(run);
            fleet.add(run);
        }
        event(config.drones() + " " + backend.name() + " vehicles started");
    }

    /** The uploaded mission: home at seq 0, the mission's items, and LAND appended (SPEC §3). */
    static List<MissionItem> upload(Mission m) {
        List<MissionItem> items = new ArrayList<>();
        items.add(MissionItem.waypoint(m.start()));
        items.addAll(m.items());
        items.add(MissionItem.landHere());
        return items;
    }

    /**
     * Gives an order once this drone's start delay has passed (at once without start jitter). The delays are
     * drawn in drone id order from their own stream of the run's seed.
     */
    private CompletableFuture<CommandResult> afterStartDelay(DroneNode r,
            Supplier<CompletableFuture<CommandResult>> order) {
        long delayNanos = startDelaysNanos().get(r.id - 1);
        if (delayNanos == 0) {
            return order.get();
        }
        CompletableFuture<CommandResult> done = new CompletableFuture<>();
        scheduler.after(Duration.ofNanos(delayNanos), () -> order.get().whenComplete((res, t) -> {
            if (t != null) {
                done.completeExceptionally(t);
            } else {
                done.complete(res);
            }
        }));
        return done;
    }

    /** Each drone's start delay, by drone id − 1: uniform in [0, start jitter]. */
    private List<Long> startDelaysNanos() {
        if (startDelays == null) {
            java.util.SplittableRandom random = new SplittableRandom(config.seed() ^ START_DELAY_STREAM);
            long jitter = config.startJitter().toNanos();
            // one per drone of the run, known before the vehicles start (the run's description names them)
            startDelays = java.util.stream.LongStream.range(0, config.drones())
                    .map(i -> jitter == 0 ? 0L : (long) (random.nextDouble() * jitter)).boxed().toList();
        }
        return startDelays;
    }

    /** Sends one order to every drone at once and waits for all of them; any failure aborts. */
    private void awaitCommands(String what, Function<DroneNode, CompletableFuture<CommandResult>> order)
            throws RunAbort {
        Map<DroneNode, CompletableFuture<CommandResult>> pending = new LinkedHashMap<>();
        for (DroneNode r : fleet) {
            pending.put(r, order.apply(r));
        }
        for (Map.Entry<DroneNode, CompletableFuture<CommandResult>> e : pending.entrySet()) {
            CommandResult result = waitFor(e.getValue());
            if (!result.ok()) {
                throw new RunAbort("drone " + e.getKey().id + " " + what + " failed: " + result);
            }
        }
    }

    /** Waits for an order's result; the controller's own timeouts end it. */
    private CommandResult waitFor(CompletableFuture<CommandResult> f) throws RunAbort {
        while (!f.isDone()) {
            checkVehiclesAlive();
            pause();
        }
        return f.exceptionally(t -> CommandResult.FAILED).join();
    }

    /** Waits until every drone is done; one that is not within the timeout, on both clocks, aborts the run. */
    private void awaitAll(String what, Duration timeout, Predicate<DroneNode> done) throws RunAbort {
        long since = clock.nanos();
        Map<DroneNode, Long> sinceVehicleMs = new HashMap<>();
        while (true) {
            checkVehiclesAlive();
            List<DroneNode> waiting = fleet.stream().filter(done.negate()).toList();
            if (waiting.isEmpty()) {
                return;
            }
            long now = clock.nanos();
            for (DroneNode r : waiting) {
                long vehicleMs = r.vehicleMs();
                if (vehicleMs >= 0) {
                    sinceVehicleMs.putIfAbsent(r, vehicleMs); // its own clock from its first report on
                }
                if (r.outlasted(since, sinceVehicleMs.getOrDefault(r, -1L), now, timeout)) {
                    throw new RunAbort("drone " + r.id + " did not reach " + what + " within "
                            + timeout.toSeconds() + " s");
                }
            }
            pause();
        }
    }

    private void awaitLandings() throws RunAbort {
        long deadline = testStartNanos + config.testTimeout().toNanos();
        while (!fleet.stream().allMatch(DroneNode::landed)) {
            checkVehiclesAlive();
            long now = clock.nanos();
            if (now > deadline) {
                throw new RunAbort("the test did not end within " + config.testTimeout().toSeconds() + " s");
            }
            for (DroneNode r : fleet) {
                // a drone whose protocol failed may have been landed by the engine (it refused its mission)
                if (r.landed() && !r.finishedMission() && !avoidance.emergencyLanded(r.id)
                        && avoidance.failure(r.id).isEmpty()) {
                    throw new RunAbort("drone " + r.id + " landed after waypoint " + r.waypointsReached() + " of "
                            + r.lastMissionSeq + ", before the end of its mission");
                }
                if (avoidance.isHolding(r.id)) {
                    r.progressed(now);
                } else if (!r.landed() && r.stalled(now, config.stallTimeout())) {
                    throw new RunAbort("drone " + r.id + " made no progress for " + config.stallTimeout().toSeconds()
                            + " s");
                }
            }
            if (collisionPolicy == CollisionPolicy.STOP && !collisions.isEmpty()) {
                event("collision: stopping the protocol and landing every drone");
                avoidance.close();
                landEveryone();
                return;
            }
            pause();
        }
    }

    private void checkCollisions() {
        Map<Integer, UtmPoint> positions = new LinkedHashMap<>();
        for (DroneNode r : fleet) {
            DroneState s = r.drone.state();
            if (s.hasPosition() && !r.landed()) {
                positions.put(r.id, utm.toUtm(s.relativePosition()));
            }
        }
        List<CollisionCheck.Collision> found = collisionCheck.check(positions, clock.nanos());
        for (CollisionCheck.Collision c : found) {
            if (collided.add(List.of(c.droneA(), c.droneB()))) {
                CollisionRecord record = CollisionRecord.of(c.droneA(), c.droneB(), testTimeS(c.atNanos()),
                        c.horizontalM(), c.verticalM());
                collisions.add(record);
                event(record.describe());
            }
        }
    }

    /**
     * Lands every drone and waits (bounded) for them to disarm. Every live drone is told, whatever its last report
     * says: a take-off still under way arms a drone only after the abort, and "armed" comes with the next
     * HEARTBEAT. Once LAND is confirmed (from a HEARTBEAT) the reported armed state is current.
     */
    private void landEveryone() {
        Map<DroneNode, CompletableFuture<CommandResult>> orders = new LinkedHashMap<>();
        for (DroneNode r : fleet) {
            if (!r.vehicle.died().isDone()) {
                orders.put(r, r.drone.action().land().exceptionally(t -> CommandResult.FAILED));
            }
        }
        // a drone that did not confirm LAND (silent, refusing) is not waited for: its armed flag is stale
        Predicate<DroneNode> landing = r -> r.drone.state().armed() && !r.vehicle.died().isDone()
                && orders.get(r).getNow(CommandResult.FAILED).ok();
        long deadline = clock.nanos() + Duration.ofSeconds(90).toNanos();
        while (clock.nanos() < deadline && (orders.values().stream().anyMatch(f -> !f.isDone())
                || orders.keySet().stream().anyMatch(landing))) {
            pause();
        }
    }

    /**
     * The simulation clock assumes every vehicle runs exactly speed-up times wall time; a SITL process starved of
     * CPU runs slower, its flight lasts longer on the simulation clock than on its own, and the drones no longer
     * share one time line.
     */
    private void reportSlowVehicles() {
        for (DroneNode r : fleet) {
            double rate = r.drone.telemetry().vehicleClockRate();
            if (Math.abs(rate - 1) > CLOCK_RATE_TOLERANCE) {
                warn(String.format(Locale.ROOT, "drone %d ran at %.2f of the simulation clock "
                        + "(speed-up %.1f asked, about %.1f delivered): %s", r.id, rate, config.speedup(),
                        rate * config.speedup(), backend.ownClock()
                                ? "its times are read from its own clock, but the drones no longer shared one "
                                        + "time line; a lower --speedup keeps them together"
                                : "its times are overstated; use a lower --speedup"));
            }
        }
    }

    private void checkVehiclesAlive() throws RunAbort {
        Optional<String> stop = control.stopRequested();
        if (stop.isPresent()) {
            throw new RunAbort(stop.get(), true);
        }
        String fatal = avoidance.fatal();
        if (fatal != null) {
            throw new RunAbort(fatal);
        }
        for (DroneNode r : fleet) {
            CompletableFuture<String> died = r.vehicle.died();
            if (died.isDone()) {
                throw new RunAbort("drone " + r.id + " died: " + died.getNow("unknown reason"));
            }
            if (r.drone.silent()) {
                throw new RunAbort("drone " + r.id + " stopped answering (no MAVLink message for the link timeout)");
            }
        }
    }

    /** Lets the next instant's events run (paced: no earlier than their wall deadline). */
    private void pause() {
        scheduler.idle();
    }

    /** Something went wrong that the run survives: said at once, and kept in the results. */
    void warn(String text) {
        String line = String.format(Locale.ROOT, "%.1f s: %s", clock.seconds(), text);
        warnings.add(line);
        event("warning: " + text);
    }

    private void enter(Phase next) {
        phase = next;
        listener.phase(next, clock.seconds());
    }

    private void event(String text) {
        listener.event(text, clock.seconds());
    }

    private double testTimeS(long nanos) {
        return testStartNanos < 0 ? 0 : (nanos - testStartNanos) / 1e9;
    }

    private RunResult result(String abortReason, boolean interrupted) {
        long now = clock.nanos();
        List<DroneResult> drones = new ArrayList<>();
        double testEnd = 0;
        Map<Integer, Double> ownClock = new LinkedHashMap<>(); // vehicle seconds per simulated second, by id
        for (DroneNode r : fleet) {
            long end = r.landed() ? r.landedNanos() : now;
            double flight = testStartNanos < 0 ? 0 : testTimeS(end);
            DroneStats stats = testStartNanos < 0 ? DroneStats.NONE : avoidance.stats(r.id, end);
            Map<String, Double> states = stats.stateTimesS();
            double own = backend.ownClock() ? r.vehicleFlightS() : Double.NaN;
            if (!Double.isNaN(own) && flight > 0) {
                // the vehicle's own clock measured the flight; the states share it out as on the simulation clock
                double factor = own / flight;
                ownClock.put(r.id, factor);
                Map<String, Double> scaled = new LinkedHashMap<>();
                states.forEach((k, v) -> scaled.put(k, v * factor));
                states = scaled;
                flight = own;
            }
            testEnd = Math.max(testEnd, flight);
            drones.add(new DroneResult(r.id, r.speedMps, flight, r.landed(), r.waypointsReached(), states,
                    (int) (long) stats.counters().getOrDefault(DroneStats.RISKS_SOLVED, 0L),
                    avoidance.emergencyLanded(r.id), r.track(), stats.counters(), avoidance.failure(r.id),
                    r.drone.resends(), stats.measures()));
        }
        List<CollisionRecord> reported = collisions.stream()
                .map(c -> c.atTimeS(c.timeS() * ownClock.getOrDefault(c.droneA(), 1.0))).toList();
        Outcome outcome = Outcome.of(interrupted, abortReason != null, !collisions.isEmpty(),
                collisionPolicy == CollisionPolicy.STOP || avoidance.avoidsCollisions(),
                drones.stream().anyMatch(d -> !d.protocolFailure().isEmpty()));
        Map<String, String> configuration = describe();
        if (!ownClock.isEmpty()) {
            configuration.put("vehicleClock", "flight, state and collision times from each vehicle's time_boot_ms");
            configuration.put("vehicleClockRateDuringTest", ownClock.entrySet().stream()
                    .map(e -> String.format(Locale.ROOT, "%d:%.3f", e.getKey(), e.getValue()))
                    .collect(Collectors.joining(",")));
        }
        return new RunResult(scenario.name(), backend.name(), avoidance.name(),
                config.virtual() ? Double.NaN : config.speedup(), config.seed(),
                outcome.label(), abortReason, testEnd, drones, reported,
                metres(collisionCheck.minimumSeparation()), metres(collisionCheck.minimumHorizontalSeparation()),
                metres(collisionCheck.minimumVerticalSeparation()),
                avoidance.beaconStats(), configuration, warnings, loop.isPaced() ? loop.pacing() : null,
                waits.result());
    }

    private static double metres(Optional<CollisionCheck.Separation> s) {
        return s.map(CollisionCheck.Separation::distanceM).orElse(Double.NaN);
    }

    private Map<String, String> describe() {
        Map<String, String> configuration = new LinkedHashMap<>();
        configuration.put("scenario", ReportPaths.shown(scenario.folder()));
        configuration.put("backend", backend.name());
        configuration.put("collisions", collisionPolicy.name().toLowerCase(Locale.ROOT));
        // the engine's, whatever the protocol (its own file may set them): without them a run cannot be repeated
        configuration.putAll(medium.toProperties());
        configuration.putAll(config.describe());
        if (!config.startJitter().isZero()) {
            configuration.put("startDelaysS", startDelaysNanos().stream()
                    .map(n -> String.format(Locale.ROOT, "%.3f", n / 1e9)).collect(Collectors.joining(",")));
        }
        configuration.putAll(avoidance.describe());
        return configuration;
    }

    private void shutDown() {
        for (DroneNode r : fleet) {
            controller.detach(r.drone); // first, so that the vehicle going away is no lost link
            r.vehicle.close();
        }
    }

    /** Why a run stops early; its message is the one line reported. */
    private static final class RunAbort extends Exception {
        /** Stopped by the user rather than by a fault. */
        final boolean interrupted;

        RunAbort(String message) {
            this(message, false);
        }

        RunAbort(String message, boolean interrupted) {
            super(message);
            this.interrupted = interrupted;
        }
    }
}
