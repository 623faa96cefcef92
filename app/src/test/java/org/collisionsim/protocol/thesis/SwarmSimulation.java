package org.collisionsim.protocol.thesis;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.function.BooleanSupplier;
import org.collisionsim.clock.ManualClock;
import org.collisionsim.geo.Utm;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.api.InputException;
import org.collisionsim.mission.Mission;
import org.collisionsim.mission.MissionItem;
import org.collisionsim.mission.Scenario;
import org.collisionsim.mission.ScenarioLoader;

/**
 * Point-mass drones, each with its own CollisionDetector and BeaconPlanner (the real ones), exchanging beacons in
 * process on a manual clock: 100 ms physics ticks, a beacon every 200 ms, a risk check a second per drone (drone k
 * at k·300 ms into each second, so the drones do not decide in lockstep). No threads, sockets or MAVLink: only the
 * protocol is under test. Faults are injected per drone: orders its controller loses, a radio that goes silent.
 */
final class SwarmSimulation {

    static final ProtocolConfig CONFIG = ProtocolConfig.defaults();
    static final long TICK_NANOS = 100_000_000L;
    private static final long TICKS_PER_SECOND = 1_000_000_000L / TICK_NANOS;
    /** An emergency landing from the test altitude: its beacons go on while it descends, then it disarms. */
    private static final long LANDING_TICKS = 20 * TICKS_PER_SECOND;

    private final ManualClock clock = new ManualClock();
    private final List<PointMass> drones = new ArrayList<>();
    private double minDistanceM = Double.MAX_VALUE;
    private String closestPair = "";
    private long ticks;
    private final List<String> log = new ArrayList<>();

    /**
     * The drones of a scenario folder (missions/...), drone k flying mission k at its speed from its first waypoint
     * on (take-off is not simulated: every drone starts its mission at once, at the altitude of its first waypoint).
     */
    static SwarmSimulation of(Path folder) throws InputException {
        Scenario scenario = new ScenarioLoader().load(folder, 5, null);
        SwarmSimulation sim = new SwarmSimulation();
        Utm utm = Utm.containing(scenario.mission(1).start());
        for (int id = 1; id <= scenario.droneCount(); id++) {
            Mission m = scenario.mission(id);
            List<UtmPoint> route = new ArrayList<>();
            for (MissionItem item : m.waypoints()) {
                route.add(utm.toUtm(item.position()));
            }
            sim.add(id, scenario.speedMps(id), route.toArray(UtmPoint[]::new));
        }
        return sim;
    }

    /** Adds a drone flying {@code route} (first point: where it starts) at {@code speedMps}. */
    PointMass add(int id, double speedMps, UtmPoint... route) {
        PointMass d = new PointMass(id, List.of(route), speedMps);
        drones.add(d);
        return d;
    }

    /** Runs until every drone finished its route or landed, or for at most {@code maxSeconds}. */
    SwarmSimulation run(long maxSeconds) {
        return runUntil(maxSeconds, () -> drones.stream().allMatch(PointMass::disarmed));
    }

    /** Runs until {@code stop} holds (checked every tick), or for at most {@code maxSeconds}. */
    SwarmSimulation runUntil(long maxSeconds, BooleanSupplier stop) {
        long end = ticks + maxSeconds * TICKS_PER_SECOND;
        while (ticks < end && !stop.getAsBoolean()) {
            tick();
        }
        return this;
    }

    private void tick() {
        long now = clock.nanos();
        if (ticks % 2 == 0) {
            drones.forEach(d -> d.sendBeacon(now));
        }
        for (PointMass d : drones) {
            if ((ticks + 3L * d.id) % TICKS_PER_SECOND == 0 && !d.done()) {
                for (Transition t : d.detector.step(now, d.input(now, drones))) {
                    d.transitions.add(t);
                    log.add(String.format("[%5.1f] drone %d: %d -> %s (%d)", now / 1e9, d.id, t.number(),
                            d.detector.state(), d.detector.avoidingId()));
                }
            }
        }
        drones.forEach(PointMass::move);
        for (int i = 0; i < drones.size(); i++) {
            for (int j = i + 1; j < drones.size(); j++) {
                PointMass a = drones.get(i);
                PointMass b = drones.get(j);
                if (a.airborne() && b.airborne() && a.position.distance3dM(b.position) < minDistanceM) {
                    minDistanceM = a.position.distance3dM(b.position);
                    closestPair = a.id + "-" + b.id;
                }
            }
        }
        ticks++;
        clock.advance(Duration.ofNanos(TICK_NANOS));
    }

    List<PointMass> drones() {
        return List.copyOf(drones);
    }

    double minDistanceM() {
        return minDistanceM;
    }

    long seconds() {
        return ticks / TICKS_PER_SECOND;
    }

    /** Closest approach and every drone's transitions, to explain a failed assertion. */
    String report() {
        StringBuilder sb = new StringBuilder(String.format("min distance %.2f m (%s) after %d s%n", minDistanceM,
                closestPair, seconds()));
        drones.forEach(d -> sb.append("drone ").append(d.id).append(' ').append(d.detector.state()).append(' ')
                .append(d.transitions.stream().map(t -> String.valueOf(t.number())).toList()).append('\n'));
        log.forEach(line -> sb.append(line).append('\n'));
        return sb.toString();
    }

    /** A drone as a point with limited acceleration, obeying the detector's orders (but the lost ones). */
    final class PointMass implements AvoidanceActions, BeaconSource {
        private static final double ACCEL_MPS2 = 3;
        private static final double DT_S = TICK_NANOS / 1e9;
        private static final double GO_TO_SPEED_MPS = 5;

        enum Mode { AUTO, HOLD, GO_TO, LAND }

        final int id;
        final List<UtmPoint> route;
        final double cruiseMps;
        final CollisionDetector detector;
        final List<Transition> transitions = new ArrayList<>();
        private final BeaconPlanner planner;
        private final Set<String> lostOrders = new HashSet<>();
        private boolean radioOn = true;
        UtmPoint position;
        private double vEast;
        private double vNorth;
        private int next = 1;
        private Mode mode = Mode.AUTO;
        private UtmPoint goTo;
        private long landingTicks;
        private TimedBeacon lastBeacon;

        PointMass(int id, List<UtmPoint> route, double cruiseMps) {
            this.id = id;
            this.route = route;
            this.cruiseMps = cruiseMps;
            this.position = route.get(0);
            this.detector = new CollisionDetector(id, CONFIG, this);
            this.planner = new BeaconPlanner(id, CONFIG, this);
        }

        /** Its controller loses every later order of this kind ("stop", "moveTo", "resume"). */
        PointMass losing(String order) {
            lostOrders.add(order);
            return this;
        }

        /** Its radio goes silent from now on: the others' copies of its beacon expire after t1. */
        void silence() {
            radioOn = false;
        }

        boolean finished() {
            return next >= route.size() && speed() < 0.1;
        }

        boolean done() {
            return finished() || mode == Mode.LAND;
        }

        /** Landing drones are left out of the closest approach: they go down, the point mass does not. */
        boolean airborne() {
            return !done();
        }

        /** Landed at the end of its route or in an emergency: its beacons stopped with its motors. */
        boolean disarmed() {
            return done() && landingTicks >= LANDING_TICKS;
        }

        double speed() {
            return Math.hypot(vEast, vNorth);
        }

        DetectorInput input(long now, List<PointMass> all) {
            Map<Integer, TimedBeacon> heard = new HashMap<>();
            for (PointMass other : all) {
                TimedBeacon b = other.lastBeacon;
                if (other != this && b != null && now - b.atNanos() < CONFIG.beaconExpiration().toNanos()) {
                    heard.put(other.id, b);
                }
            }
            return new DetectorInput(position, speed(), lastBeacon,
                    planner.resuming(new OwnFix(now, position, cruiseMps), remainingWaypoints(), now), heard);
        }

        void sendBeacon(long now) {
            if (radioOn && !disarmed()) {
                lastBeacon = new TimedBeacon(planner.next(now), now);
            }
        }

        void move() {
            if (done()) {
                // Landing, at the end of the route or in an emergency: it takes no more orders (ThesisDrone).
                landingTicks++;
                vEast = 0;
                vNorth = 0;
                return;
            }
            UtmPoint target = switch (mode) {
                case AUTO -> next < route.size() ? route.get(next) : position;
                case GO_TO -> goTo;
                default -> position;
            };
            double maxSpeed = mode == Mode.GO_TO ? GO_TO_SPEED_MPS : cruiseMps;
            double dx = target.eastingM() - position.eastingM();
            double dy = target.northingM() - position.northingM();
            double dist = Math.hypot(dx, dy);
            double wantEast = 0;
            double wantNorth = 0;
            if (dist > 0.05) {
                // Brake in time to stop at the target, as a copter does at a waypoint.
                double want = Math.min(maxSpeed, Math.sqrt(2 * ACCEL_MPS2 * dist));
                wantEast = dx / dist * want;
                wantNorth = dy / dist * want;
            }
            double ax = wantEast - vEast;
            double ay = wantNorth - vNorth;
            double dv = Math.hypot(ax, ay);
            double maxDv = ACCEL_MPS2 * DT_S;
            if (dv > maxDv) {
                ax *= maxDv / dv;
                ay *= maxDv / dv;
            }
            vEast += ax;
            vNorth += ay;
            position = new UtmPoint(position.eastingM() + vEast * DT_S, position.northingM() + vNorth * DT_S,
                    position.altM(), position.zone(), position.south());
            if (mode == Mode.AUTO && next < route.size() && position.horizontalDistanceM(route.get(next)) < 1) {
                next++;
            }
        }

        @Override
        public OwnFix fix() {
            return new OwnFix(clock.nanos(), position, speed());
        }

        @Override
        public Status status() {
            return detector.status();
        }

        @Override
        public int eventCount() {
            return detector.eventCount();
        }

        @Override
        public List<UtmPoint> remainingWaypoints() {
            return route.subList(Math.min(next, route.size()), route.size());
        }

        @Override
        public Optional<UtmPoint> safePoint() {
            return detector.safePoint();
        }

        @Override
        public void stop() {
            obey("stop", Mode.HOLD);
        }

        @Override
        public void moveTo(UtmPoint safePoint) {
            if (!lostOrders.contains("moveTo")) {
                goTo = safePoint;
            }
            obey("moveTo", Mode.GO_TO);
        }

        @Override
        public void resume() {
            obey("resume", Mode.AUTO);
        }

        @Override
        public void land() {
            mode = Mode.LAND;
        }

        private void obey(String order, Mode to) {
            if (!lostOrders.contains(order) && mode != Mode.LAND) {
                mode = to;
            }
        }
    }
}
