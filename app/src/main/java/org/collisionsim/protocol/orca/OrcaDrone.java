package org.collisionsim.protocol.orca;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.collisionsim.api.Datagram;
import org.collisionsim.api.DroneContext;
import org.collisionsim.api.DroneProtocol;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.OrderOutcome;
import org.collisionsim.api.OwnState;
import org.collisionsim.api.ProtocolView;
import org.collisionsim.api.Timer;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.api.Waypoint;

/**
 * ORCA on one drone. It beacons its position and velocity; every period it takes the neighbours heard within range,
 * builds each one's ORCA half-plane (half the responsibility each) and solves for the velocity closest to its
 * preferred one, towards its current waypoint at its planned speed. When that velocity departs from the preferred
 * one by more than {@code orca.engageMps}, it leaves its mission and flies it with velocity orders (a new order only
 * when it changed by more than {@code orca.reorderMps}, one order at a time); once the preferred velocity has been
 * allowed by every half-plane for {@code orca.releaseS}, it resumes its mission.
 */
final class OrcaDrone implements DroneProtocol {

    static final String NORMAL = DroneStats.NORMAL;
    static final String AVOIDING = "AVOIDING";
    /** Reciprocity: each drone takes half of the change of relative velocity. */
    static final double SHARE = 0.5;

    private record Neighbour(OrcaBeacon beacon, long heardNanos) {
    }

    private final DroneContext drone;
    private final OrcaSettings s;
    private final long neighbourTimeoutNanos;
    private final Map<Integer, Neighbour> neighbours = new TreeMap<>();
    private final OwnVelocity ownVelocity = new OwnVelocity();
    private final List<Timer> timers = new ArrayList<>();

    private boolean flying;
    private String state = NORMAL;
    private long stateSinceNanos = -1;
    private final Map<String, Double> stateTimesS = new LinkedHashMap<>();
    private long feasibleSinceNanos = -1;
    private boolean orderPending;
    private Orca.Vec lastOrdered;
    private long lastOrderNanos;
    private int nearestId = -1;

    private long engagements;
    private long velocityOrders;
    private long resumes;
    private long ordersNotDone;
    private long beaconsSent;
    private long beaconsHeard;
    private long malformedBeacons;
    private double maxDeviationMps;
    private double minNeighbourDistanceM = Double.NaN;

    OrcaDrone(DroneContext drone, OrcaSettings settings) {
        this.drone = drone;
        this.s = settings;
        this.neighbourTimeoutNanos = Math.max(1_000_000_000L, 3 * settings.beaconPeriod().toNanos());
        stateTimesS.put(NORMAL, 0.0);
        stateTimesS.put(AVOIDING, 0.0);
    }

    @Override
    public void start() {
        timers.add(drone.every(s.beaconPeriod(), this::beacon));
    }

    @Override
    public void testStarted() {
        flying = true;
        stateSinceNanos = drone.nowNanos();
        timers.add(drone.every(s.period(), this::tick));
    }

    @Override
    public void landed() {
        // a landed drone is no obstacle to the others (they fly above it): it goes silent and its neighbours drop it
        setState(NORMAL);
        flying = false;
        timers.forEach(Timer::cancel);
    }

    @Override
    public void testFinished() {
        if (flying) {
            setState(state);
        }
        flying = false;
        timers.forEach(Timer::cancel);
    }

    @Override
    public boolean holding() {
        return AVOIDING.equals(state);
    }

    private void beacon() {
        OwnState own = drone.state();
        if (!own.hasPosition()) {
            return;
        }
        Orca.Vec v = ownVelocity.update(own);
        OrcaBeacon b = new OrcaBeacon(drone.droneId(), own.positionNanos(), own.utm().eastingM(),
                own.utm().northingM(), own.utm().altM(), v.y(), v.x());
        if (drone.radio().send(b.encode())) {
            beaconsSent++;
        }
    }

    private void listen(long now) {
        for (Datagram d : drone.radio().receive()) {
            OrcaBeacon b = OrcaBeacon.decode(d.payload());
            if (b == null || b.droneId() != d.senderId()) {
                malformedBeacons++;
                continue;
            }
            beaconsHeard++;
            Neighbour old = neighbours.get(b.droneId());
            if (old == null || old.beacon().positionNanos() <= b.positionNanos()) {
                neighbours.put(b.droneId(), new Neighbour(b, d.receivedNanos()));
            }
        }
        neighbours.values().removeIf(n -> now - n.heardNanos() > neighbourTimeoutNanos);
    }

    private void tick() {
        long now = drone.nowNanos();
        listen(now);
        OwnState own = drone.state();
        if (!flying || !own.hasPosition()) {
            return;
        }
        Orca.Vec velocity = ownVelocity.update(own);
        double ownAgeS = (now - own.positionNanos()) / 1e9;
        Orca.Vec position = new Orca.Vec(own.utm().eastingM(), own.utm().northingM()).plus(velocity.times(ownAgeS));
        double maxSpeed = s.maxSpeedMps() > 0 ? s.maxSpeedMps() : Math.max(drone.plannedSpeedMps(), 0.1);
        Orca.Vec preferred = preferred(own, position, velocity, maxSpeed);

        Orca.Vec current = flown(velocity);
        List<Orca.HalfPlane> planes = new ArrayList<>();
        double nearest = Double.POSITIVE_INFINITY;
        nearestId = -1;
        for (Neighbour n : neighbours.values()) {
            OrcaBeacon b = n.beacon();
            Orca.Vec v = new Orca.Vec(b.eastMps(), b.northMps());
            Orca.Vec p = new Orca.Vec(b.eastM(), b.northM()).plus(v.times((now - b.positionNanos()) / 1e9));
            Orca.Vec relative = p.minus(position);
            double distance = relative.length();
            if (distance > s.neighbourRangeM()) {
                continue;
            }
            if (distance < nearest) {
                nearest = distance;
                nearestId = b.droneId();
            }
            planes.add(Orca.halfPlane(relative, current, v, 2 * s.radiusM(), s.timeHorizonS(),
                    s.period().toNanos() / 1e9, SHARE));
        }
        if (!planes.isEmpty() && (Double.isNaN(minNeighbourDistanceM) || nearest < minNeighbourDistanceM)) {
            minNeighbourDistanceM = nearest;
        }
        Orca.Vec chosen = planes.isEmpty() ? preferred : Orca.solve(planes, maxSpeed, preferred);
        double deviation = chosen.minus(preferred).length();
        if (!planes.isEmpty()) {
            maxDeviationMps = Math.max(maxDeviationMps, deviation);
        }
        if (NORMAL.equals(state)) {
            if (!planes.isEmpty() && deviation > s.engageMps()) {
                engagements++;
                setState(AVOIDING);
                feasibleSinceNanos = -1;
                lastOrdered = null;
                drone.log("ORCA: avoiding drone " + nearestId + " (" + Math.round(nearest) + " m), velocity "
                        + describe(chosen) + " instead of " + describe(preferred));
                order(chosen);
            }
            return;
        }
        if (Orca.feasible(planes, preferred)) {
            if (feasibleSinceNanos < 0) {
                feasibleSinceNanos = now;
            }
            if ((now - feasibleSinceNanos) / 1e9 >= s.releaseS() && !orderPending) {
                resume();
                return;
            }
        } else {
            feasibleSinceNanos = -1;
        }
        if (lastOrdered == null || chosen.minus(lastOrdered).length() > s.reorderMps()) {
            order(chosen);
        }
    }

    /**
     * The velocity it flies as ORCA counts it: the paper's agents fly the velocity they chose, so while it avoids, the
     * one it was ordered (the measured one lags an order by seconds, and half-planes built on it would chase the
     * lag); its measured velocity otherwise. Its beacons carry the measured velocity: beaconing the ordered one
     * instead was measured worse (drones that stood still while their neighbours counted them at speed: deadlocks
     * and collisions in missions/multi, docs/protocols.md).
     */
    private Orca.Vec flown(Orca.Vec measured) {
        return AVOIDING.equals(state) && lastOrdered != null ? lastOrdered : measured;
    }

    /** Towards the current waypoint at the planned speed (slower in the last second); its own velocity without one. */
    private Orca.Vec preferred(OwnState own, Orca.Vec position, Orca.Vec velocity, double maxSpeed) {
        UtmPoint target = null;
        for (Waypoint w : drone.mission()) {
            if (w.seq() == own.currentWaypoint() && w.seq() != 0) {
                target = w.utm();
            }
        }
        if (target == null) {
            return velocity.length() > maxSpeed ? velocity.unit().times(maxSpeed) : velocity;
        }
        Orca.Vec toTarget = new Orca.Vec(target.eastingM(), target.northingM()).minus(position);
        double speed = Math.min(Math.min(drone.plannedSpeedMps(), maxSpeed), toTarget.length() / 1.0);
        return toTarget.unit().times(speed);
    }

    private void order(Orca.Vec v) {
        long now = drone.nowNanos();
        if (orderPending || lastOrdered != null && now - lastOrderNanos < s.orderInterval().toNanos()) {
            return; // a later period sends what is wanted then
        }
        orderPending = true;
        lastOrdered = v;
        lastOrderNanos = now;
        velocityOrders++;
        drone.setVelocity(v.y(), v.x(), 0).thenAccept(outcome -> {
            orderPending = false;
            if (outcome != OrderOutcome.DONE) {
                ordersNotDone++;
                lastOrdered = null;
                drone.log("ORCA: velocity order " + outcome);
            }
        });
    }

    private void resume() {
        orderPending = true;
        resumes++;
        setState(NORMAL);
        drone.log("ORCA: the preferred velocity is free again; resuming the mission");
        drone.resumeMission().thenAccept(outcome -> {
            orderPending = false;
            if (outcome != OrderOutcome.DONE) {
                ordersNotDone++;
                drone.log("ORCA: resume " + outcome);
            }
        });
    }

    private void setState(String next) {
        long now = drone.nowNanos();
        if (stateSinceNanos >= 0 && flying) {
            stateTimesS.merge(state, (now - stateSinceNanos) / 1e9, Double::sum);
        }
        stateSinceNanos = now;
        state = next;
    }

    private static String describe(Orca.Vec v) {
        return String.format(java.util.Locale.ROOT, "(%.1f N, %.1f E) m/s", v.y(), v.x());
    }

    @Override
    public ProtocolView view(long nowNanos) {
        return new ProtocolView(state, AVOIDING.equals(state) ? nearestId : -1, List.of());
    }

    @Override
    public DroneStats stats(long untilNanos) {
        Map<String, Double> times = new LinkedHashMap<>(stateTimesS);
        if (flying && stateSinceNanos >= 0 && untilNanos > stateSinceNanos) {
            times.merge(state, (untilNanos - stateSinceNanos) / 1e9, Double::sum);
        }
        Map<String, Long> counters = new LinkedHashMap<>();
        counters.put("engagements", engagements);
        counters.put("velocityOrders", velocityOrders);
        counters.put("resumes", resumes);
        counters.put("ordersNotDone", ordersNotDone);
        counters.put("beaconsSent", beaconsSent);
        counters.put("beaconsHeard", beaconsHeard);
        counters.put("malformedBeacons", malformedBeacons);
        Map<String, Double> measures = new LinkedHashMap<>();
        measures.put("maxDeviationMps", maxDeviationMps);
        if (!Double.isNaN(minNeighbourDistanceM)) {
            measures.put("minNeighbourDistanceM", minNeighbourDistanceM);
        }
        return new DroneStats(times, counters, measures);
    }
}
