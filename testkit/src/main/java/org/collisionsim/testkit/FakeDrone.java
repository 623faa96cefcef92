package org.collisionsim.testkit;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionStage;
import java.util.random.RandomGenerator;
import org.collisionsim.api.DroneContext;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.Manoeuvre;
import org.collisionsim.api.OrderOutcome;
import org.collisionsim.api.OwnState;
import org.collisionsim.api.Radio;
import org.collisionsim.api.Timer;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.api.Waypoint;

/**
 * One drone's context in a unit test, on a {@link ManualClock}: the test sets its state and mission, the protocol's
 * timers run as the clock advances, its orders are recorded and answered (by default {@code DONE}, at the clock's
 * next step, never inline, as the engine answers them), its log lines kept. It does not fly: a test moves it with
 * {@link #setState} or {@link #placeAt}, and says when a manoeuvre ({@link #flyTo}, {@link #changeAltitude}) has
 * arrived with {@link #arrive}; the next order ends an awaited one REFUSED, as the engine does.
 *
 * <p>Its {@link #toUtm} is a local flat projection around {@code origin} (metres east and north, zone 0), close to
 * UTM over a few kilometres and free of any projection library.
 */
public final class FakeDrone implements DroneContext {

    private static final double EARTH_RADIUS_M = 6_371_008.8;

    /**
     * An order the protocol gave, as recorded, with what it had: {@code target} (MOVE_TO, FLY_TO), {@code value}
     * (SET_SPEED: m/s; CHANGE_ALTITUDE: m; SET_CURRENT_WAYPOINT: the seq), {@code velocity} (SET_VELOCITY); null or
     * NaN where it had none.
     */
    public record Order(Kind kind, GeoPoint target, double value, Velocity velocity, long atNanos) {
        public enum Kind { STOP, MOVE_TO, FLY_TO, CHANGE_ALTITUDE, SET_CURRENT_WAYPOINT, SET_VELOCITY, RESUME_MISSION,
            SET_SPEED, LAND }

        /** The speed of a SET_SPEED order. */
        public double speedMps() {
            return kind == Kind.SET_SPEED ? value : Double.NaN;
        }
    }

    /** A velocity order's velocity, m/s. */
    public record Velocity(double northMps, double eastMps, double upMps) {
    }

    private final int id;
    private final ManualClock clock;
    private final Radio radio;
    private final GeoPoint origin;
    private final List<Order> orders = new ArrayList<>();
    private final List<String> log = new ArrayList<>();
    private OwnState state;
    private List<Waypoint> mission = List.of();
    private int missionItems;
    private long testStartNanos = -1;
    private OrderOutcome answer = OrderOutcome.DONE;
    private CompletableFuture<OrderOutcome> awaited;
    private int droneCount = 1;
    private double plannedSpeedMps = 10;
    private RandomGenerator random;
    private Path resultsDir;

    /**
     * Drone {@code id} at {@code origin} (its home, and the projection's centre), landed and disarmed in STABILIZE,
     * with {@code radio}.
     */
    public FakeDrone(int id, ManualClock clock, GeoPoint origin, Radio radio) {
        this.id = id;
        this.clock = clock;
        this.origin = origin;
        this.radio = radio;
        this.state = new OwnState(clock.nowNanos(), origin, toUtm(origin), 0, 0, 0, "STABILIZE", false, 0);
        this.random = new SplittableRandom(id);
    }

    @Override
    public int droneId() {
        return id;
    }

    @Override
    public int droneCount() {
        return droneCount;
    }

    /** How many drones the run has (1 unless set; a {@link Swarm} sets its size). */
    public void setDroneCount(int n) {
        droneCount = n;
    }

    @Override
    public double plannedSpeedMps() {
        return plannedSpeedMps;
    }

    /** The mission's planned speed (10 m/s unless set). */
    public void setPlannedSpeedMps(double speedMps) {
        plannedSpeedMps = speedMps;
    }

    @Override
    public RandomGenerator random() {
        return random;
    }

    /** Seeds the drone's random numbers (by default with its id), as the engine does from the run's seed. */
    public void seedRandom(long seed) {
        random = new SplittableRandom(seed);
    }

    /**
     * A file under {@code resultsDir}/protocol-files/drone-&lt;id&gt;/, as the engine places it in the run's results;
     * {@link #setResultsDir} first.
     */
    @Override
    public Path resultFile(String fileName) {
        if (!fileName.matches("[A-Za-z0-9_-][A-Za-z0-9._-]*")) {
            throw new IllegalArgumentException("not a plain file name: '" + fileName + "'");
        }
        if (resultsDir == null) {
            throw new IllegalStateException("no results folder: setResultsDir first");
        }
        Path dir = resultsDir.resolve("protocol-files").resolve("drone-" + id);
        try {
            Files.createDirectories(dir);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return dir.resolve(fileName);
    }

    /** Where {@link #resultFile} puts the protocol's files (a test's temporary folder). */
    public void setResultsDir(Path dir) {
        resultsDir = dir;
    }

    @Override
    public long nowNanos() {
        return clock.nowNanos();
    }

    @Override
    public long testStartNanos() {
        return testStartNanos;
    }

    /** When the test started (simulation nanos), as the engine sets it for every drone. */
    public void setTestStartNanos(long nanos) {
        testStartNanos = nanos;
    }

    @Override
    public OwnState state() {
        return state;
    }

    public void setState(OwnState s) {
        state = s;
    }

    /**
     * Puts the drone at {@code position} (altitude relative to home), flying in {@code mode} at {@code speedMps}
     * towards {@code headingDeg}, armed, now.
     */
    public void placeAt(GeoPoint position, double speedMps, double headingDeg, String mode) {
        state = new OwnState(clock.nowNanos(), position, toUtm(position), speedMps, 0, headingDeg, mode, true,
                state.currentWaypoint());
    }

    /** The mission item it flies to now (as the flight controller reports it). */
    public void reportCurrentWaypoint(int seq) {
        OwnState o = state;
        state = new OwnState(o.positionNanos(), o.position(), o.utm(), o.groundSpeedMps(), o.climbMps(),
                o.headingDeg(), o.mode(), o.armed(), seq);
    }

    @Override
    public List<Waypoint> mission() {
        return mission;
    }

    @Override
    public int missionItems() {
        return missionItems;
    }

    /** The uploaded mission: these positional items (seq 0 the home) and a final LAND. */
    public void setMission(List<GeoPoint> points) {
        List<Waypoint> w = new ArrayList<>();
        for (int i = 0; i < points.size(); i++) {
            w.add(new Waypoint(i, points.get(i), toUtm(points.get(i))));
        }
        mission = List.copyOf(w);
        missionItems = points.size() + 1;
    }

    @Override
    public Radio radio() {
        return radio;
    }

    @Override
    public Timer every(Duration period, Runnable task) {
        return clock.every(period, task);
    }

    @Override
    public Timer after(Duration delay, Runnable task) {
        return clock.after(delay, task);
    }

    @Override
    public CompletionStage<OrderOutcome> stop() {
        return order(Order.Kind.STOP, null, Double.NaN, null);
    }

    @Override
    public CompletionStage<OrderOutcome> moveTo(GeoPoint target) {
        return order(Order.Kind.MOVE_TO, target, Double.NaN, null);
    }

    @Override
    public Manoeuvre flyTo(GeoPoint target) {
        return manoeuvre(order(Order.Kind.FLY_TO, target, Double.NaN, null));
    }

    @Override
    public Manoeuvre changeAltitude(double altitudeM) {
        return manoeuvre(order(Order.Kind.CHANGE_ALTITUDE, null, altitudeM, null));
    }

    @Override
    public CompletionStage<OrderOutcome> setCurrentWaypoint(int seq) {
        return order(Order.Kind.SET_CURRENT_WAYPOINT, null, seq, null);
    }

    @Override
    public CompletionStage<OrderOutcome> setVelocity(double northMps, double eastMps, double upMps) {
        return order(Order.Kind.SET_VELOCITY, null, Double.NaN, new Velocity(northMps, eastMps, upMps));
    }

    @Override
    public CompletionStage<OrderOutcome> resumeMission() {
        return order(Order.Kind.RESUME_MISSION, null, Double.NaN, null);
    }

    @Override
    public CompletionStage<OrderOutcome> setSpeed(double speedMps) {
        return order(Order.Kind.SET_SPEED, null, speedMps, null);
    }

    @Override
    public CompletionStage<OrderOutcome> land() {
        return order(Order.Kind.LAND, null, Double.NaN, null);
    }

    /**
     * The awaited manoeuvre (the last {@link #flyTo} or {@link #changeAltitude}, if no order came since) ends with
     * {@code outcome} at the clock's next step; false when none is awaited.
     */
    public boolean arrive(OrderOutcome outcome) {
        CompletableFuture<OrderOutcome> a = awaited;
        if (a == null) {
            return false;
        }
        awaited = null;
        clock.after(Duration.ZERO, () -> a.complete(outcome));
        return true;
    }

    private Manoeuvre manoeuvre(CompletionStage<OrderOutcome> accepted) {
        CompletableFuture<OrderOutcome> arrived = new CompletableFuture<>();
        awaited = arrived;
        accepted.thenAccept(o -> {
            if (!o.done() && awaited == arrived) {
                awaited = null;
                arrived.complete(new OrderOutcome(OrderOutcome.Status.REFUSED, "the order was not accepted: " + o));
            }
        });
        return Manoeuvre.of(accepted, arrived);
    }

    /** How the following orders end (by default {@link OrderOutcome#DONE}). */
    public void answerOrdersWith(OrderOutcome outcome) {
        answer = outcome;
    }

    /** Every order given so far, oldest first. */
    public List<Order> orders() {
        return List.copyOf(orders);
    }

    private CompletionStage<OrderOutcome> order(Order.Kind kind, GeoPoint target, double value, Velocity velocity) {
        CompletableFuture<OrderOutcome> superseded = awaited;
        if (superseded != null) {
            awaited = null;
            clock.after(Duration.ZERO, () -> superseded.complete(
                    new OrderOutcome(OrderOutcome.Status.REFUSED, "another order came first")));
        }
        orders.add(new Order(kind, target, value, velocity, clock.nowNanos()));
        CompletableFuture<OrderOutcome> outcome = new CompletableFuture<>();
        OrderOutcome now = answer;
        clock.after(Duration.ZERO, () -> outcome.complete(now));
        return outcome;
    }

    @Override
    public UtmPoint toUtm(GeoPoint p) {
        double north = Math.toRadians(p.latDeg() - origin.latDeg()) * EARTH_RADIUS_M;
        double east = Math.toRadians(p.lonDeg() - origin.lonDeg()) * EARTH_RADIUS_M
                * Math.cos(Math.toRadians(origin.latDeg()));
        return new UtmPoint(east, north, p.altM(), 0, origin.latDeg() < 0);
    }

    @Override
    public GeoPoint toGeo(UtmPoint p) {
        return offset(origin, p.eastingM(), p.northingM(), p.altM());
    }

    /** The point {@code eastM} east and {@code northM} north of {@code origin}, {@code altM} above home. */
    public static GeoPoint offset(GeoPoint origin, double eastM, double northM, double altM) {
        double lat = origin.latDeg() + Math.toDegrees(northM / EARTH_RADIUS_M);
        double lon = origin.lonDeg() + Math.toDegrees(eastM / (EARTH_RADIUS_M
                * Math.cos(Math.toRadians(origin.latDeg()))));
        return new GeoPoint(lat, lon, altM);
    }

    @Override
    public void log(String message) {
        log.add("drone " + id + ": " + message);
    }

    /** Every line the protocol logged, oldest first, prefixed with the drone as in the run's log. */
    public List<String> logLines() {
        return List.copyOf(log);
    }
}
