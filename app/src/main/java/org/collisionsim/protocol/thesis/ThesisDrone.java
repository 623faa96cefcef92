package org.collisionsim.protocol.thesis;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.CompletionStage;
import java.util.function.Supplier;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.api.DroneContext;
import org.collisionsim.api.DroneProtocol;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.OrderOutcome;
import org.collisionsim.api.Overlay;
import org.collisionsim.api.OwnState;
import org.collisionsim.api.ProtocolView;
import org.collisionsim.api.Timer;
import org.collisionsim.api.Waypoint;

/**
 * The protocol on one drone: what its beacons are made of (telemetry, mission progress, detector state), its
 * Beaconing, its CollisionDetector, and the detector's orders carried out through the drone's orders. Beaconing
 * starts once every drone has a GPS fix; the detector acts only during the test, so that set-up and take-off are
 * never interrupted.
 */
public final class ThesisDrone implements DroneProtocol, BeaconSource, AvoidanceActions {

    /** Makes a drone's detector (MBCAP gives it its own risk check and safe-point finder). */
    public interface Detectors {
        CollisionDetector create(DroneContext drone, ProtocolConfig config, AvoidanceActions actions);
    }

    /** The thesis' own detector. */
    public static final Detectors THESIS = (drone, config, actions) ->
            new CollisionDetector(drone.droneId(), config, actions);

    /** Times an order that did not take effect is given again before the drone lands instead. */
    static final int ORDER_RETRIES = 2;

    private final DroneContext drone;
    private final ProtocolConfig config;
    private final CollisionDetector detector;
    private final BeaconInbox inbox;
    private final BeaconPlanner planner;
    /** The fastest it was seen flying its mission: the speed it would resume at (the plug-in API has no speed). */
    private double cruiseMps;
    private Beaconing beaconing;
    private Timer stepTask;
    private volatile boolean finished;

    public ThesisDrone(DroneContext drone, ProtocolConfig config, Detectors detectors) {
        this.drone = drone;
        this.config = config;
        this.detector = detectors.create(drone, config, this);
        this.inbox = new BeaconInbox(config.beaconExpiration());
        this.planner = new BeaconPlanner(drone.droneId(), config, this);
    }

    @Override
    public void start() {
        beaconing = Beaconing.start(planner, drone, config);
    }

    @Override
    public void testStarted() {
        stepTask = drone.every(config.riskCheckPeriod(), this::step);
    }

    @Override
    public void testFinished() {
        if (stepTask != null) {
            stepTask.cancel();
        }
        finish();
    }

    /** The beacons held now, with what the radio brought since the last look. */
    private Map<Integer, TimedBeacon> neighbours(long nowNanos) {
        inbox.add(drone.radio().receive());
        return inbox.receivedFor(nowNanos);
    }

    /** What the desktop draws of this drone: its risk circle, the bands of the beacons it holds, its safe point. */
    @Override
    public ProtocolView view(long nowNanos) {
        List<Overlay> overlays = new ArrayList<>();
        OwnState s = drone.state();
        if (s.hasPosition() && s.armed()) {
            overlays.add(new Overlay(Overlay.Kind.CIRCLE, "risk distance", List.of(s.position()),
                    config.riskDistanceM()));
        }
        TimedBeacon own = beaconing == null ? null : beaconing.lastSent();
        if (own != null) {
            overlays.add(band("own predicted route", own));
        }
        neighbours(nowNanos).forEach((sender, beacon) ->
                overlays.add(band("predicted route of drone " + sender + " as received", beacon)));
        detector.safePoint().ifPresent(p -> overlays.add(new Overlay(Overlay.Kind.MARKER, "safe point",
                List.of(drone.toGeo(p)), 0)));
        return new ProtocolView(detector.state().name(), detector.avoidingId(), overlays);
    }

    /**
     * The state without the bands: a hundred drones' views cost ten times their flight. It looks at the radio as
     * {@link #view} does, so that a run's channel is advanced at the same instants, watched or not.
     */
    @Override
    public ProtocolView status(long nowNanos) {
        neighbours(nowNanos);
        return new ProtocolView(detector.state().name(), detector.avoidingId(), List.of());
    }

    private Overlay band(String label, TimedBeacon beacon) {
        UtmPoint zone = drone.mission().get(0).utm();
        List<GeoPoint> points = new ArrayList<>();
        for (Beacon.BeaconPoint p : beacon.beacon().points()) {
            points.add(drone.toGeo(new UtmPoint(p.x(), p.y(), p.z(), zone.zone(), zone.south())));
        }
        return new Overlay(Overlay.Kind.BAND, label, points, config.collisionDistanceM());
    }

    /** One risk-and-state check; a drone that has landed leaves the protocol (its beacons then expire). */
    private void step() {
        if (finished) {
            return;
        }
        long nowNanos = drone.nowNanos();
        OwnState s = drone.state();
        if (!s.armed()) {
            finish();
            return;
        }
        if (landingAtEnd(s)) {
            // Its beacons go on, so others keep clear of it, but a drone landing at the end of its mission
            // takes no more orders: a stop would interrupt the landing.
            return;
        }
        TimedBeacon own = beaconing == null ? null : beaconing.lastSent();
        ProtocolState from = detector.state(); // transitions 0 and 1 are also taken from other states (docs)
        if (from == ProtocolState.NORMAL && s.mode().equals("AUTO")) {
            cruiseMps = Math.max(cruiseMps, s.groundSpeedMps());
        }
        List<Transition> fired = detector.step(nowNanos, new DetectorInput(s.utm(), s.groundSpeedMps(), own,
                planner.resuming(new OwnFix(s.positionNanos(), s.utm(), cruiseMps), remainingWaypoints(), nowNanos),
                neighbours(nowNanos)));
        for (Transition t : fired) {
            logTransition(t, from);
            from = t.to();
        }
    }

    private void logTransition(Transition t, ProtocolState from) {
        drone.log(String.format(Locale.ROOT, "transition %d %s -> %s (%s)", t.number(), from, t.to(),
                detector.avoidingId() < 0 ? "done" : "drone " + detector.avoidingId()));
    }

    /**
     * Landing, or flying its mission's last item (the landing) in AUTO. A drone the protocol stopped just as AUTO
     * moved on to that item hovers there: it is not landing, and only the protocol can send it on.
     */
    private boolean landingAtEnd(OwnState s) {
        return s.mode().equals("LAND") || s.mode().equals("AUTO") && s.currentWaypoint() >= drone.missionItems() - 1;
    }

    private void finish() {
        finished = true;
        if (beaconing != null) {
            beaconing.close();
        }
    }

    @Override
    public boolean holding() {
        ProtocolState s = detector.state();
        return s != ProtocolState.NORMAL && s != ProtocolState.EMERGENCY_LAND;
    }

    @Override
    public boolean emergencyLanded() {
        return detector.state() == ProtocolState.EMERGENCY_LAND;
    }

    @Override
    public DroneStats stats(long untilNanos) {
        EnumMap<ProtocolState, Long> nanos = detector.stateTimesNanos();
        // The detector counts between its steps; the rest of the flight (before its first step, the final
        // landing, when it takes no orders) is normal flight.
        long stepped = nanos.values().stream().mapToLong(Long::longValue).sum();
        nanos.merge(ProtocolState.NORMAL, Math.max(0, untilNanos - drone.testStartNanos() - stepped), Long::sum);
        Map<String, Double> times = new LinkedHashMap<>();
        nanos.forEach((s, n) -> times.put(s.name(), n / 1e9));
        Map<String, Long> counters = new LinkedHashMap<>();
        counters.put(DroneStats.RISKS_SOLVED, (long) detector.eventCount());
        counters.put("beaconsSent", beaconing == null ? 0 : beaconing.sent());
        counters.put("malformedBeacons", inbox.malformed());
        return new DroneStats(times, counters);
    }

    @Override
    public OwnFix fix() {
        OwnState s = drone.state();
        return new OwnFix(s.positionNanos(), s.utm(), s.groundSpeedMps());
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
        int current = Math.max(1, drone.state().currentWaypoint());
        List<UtmPoint> out = new ArrayList<>();
        for (Waypoint w : drone.mission()) {
            if (w.seq() >= current) {
                out.add(w.utm());
            }
        }
        return out;
    }

    @Override
    public Optional<UtmPoint> safePoint() {
        return detector.safePoint();
    }

    @Override
    public void stop() {
        order("stop", drone::stop, 0);
    }

    @Override
    public void moveTo(UtmPoint safePoint) {
        GeoPoint target = drone.toGeo(safePoint);
        order("move aside", () -> drone.moveTo(target), 0);
    }

    @Override
    public void resume() {
        order("resume", drone::resumeMission, 0);
    }

    @Override
    public void land() {
        order("emergency land", drone::land, 0);
    }

    /**
     * Orders are asynchronous: the detector goes on. One that did not take effect is given again while the
     * detector still stands by it (same state), {@link #ORDER_RETRIES} times, then the drone lands: never left
     * for the deadlock timeout. Outcomes come as callbacks on the run's loop, like every other.
     */
    private void order(String what, Supplier<CompletionStage<OrderOutcome>> send, int attempt) {
        ProtocolState givenIn = detector.state();
        send.get().thenAccept(o -> {
            if (o.done() || finished || detector.state() != givenIn) {
                return; // done, or overtaken by a later order of the detector
            }
            drone.log(what + " failed: " + o + (attempt < ORDER_RETRIES ? ", again" : ""));
            if (attempt < ORDER_RETRIES) {
                order(what, send, attempt + 1);
            } else if (givenIn != ProtocolState.EMERGENCY_LAND) {
                for (Transition t : detector.orderFailed(drone.nowNanos())) {
                    logTransition(t, t.from());
                }
                drone.log("order failed: emergency land");
            }
        });
    }
}
