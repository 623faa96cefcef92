package org.collisionsim.testkit;

import java.nio.ByteBuffer;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.Datagram;
import org.collisionsim.api.DroneProtocol;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.OwnState;
import org.collisionsim.api.Protocol;

/**
 * A few drones in one process for a protocol's unit tests: a {@link FakeDrone} each on one {@link ManualClock}, and
 * an air between their radios that hands every broadcast to every other drone within {@code rangeM} (3D, the
 * positions the test gave them) at the time it was sent, the loopback medium's rule, and a datagram sent to one
 * drone to that drone alone, if in range. The protocol is made and called
 * as the engine does: {@link #start()} once every drone has a position, then {@link #startTest()},
 * {@link #advance(Duration)} as often as the test likes, {@link #finishTest()}. Drones are numbered from 1.
 */
public final class Swarm {

    private final ManualClock clock = new ManualClock();
    private final Protocol protocol;
    private final double rangeM;
    private final List<FakeDrone> drones = new ArrayList<>();
    private final List<FakeRadio> radios = new ArrayList<>();
    private final List<DroneProtocol> onDrone = new ArrayList<>();

    /** {@code positions.size()} drones, drone i+1 at {@code positions.get(i)} (its home), every drone in range. */
    public Swarm(Protocol protocol, List<GeoPoint> positions) {
        this(protocol, positions, Double.POSITIVE_INFINITY);
    }

    /** As {@link #Swarm(Protocol, List)}, a broadcast reaching only the drones within {@code rangeM}. */
    public Swarm(Protocol protocol, List<GeoPoint> positions, double rangeM) {
        if (positions.isEmpty()) {
            throw new IllegalArgumentException("a swarm needs at least one drone");
        }
        this.protocol = protocol;
        this.rangeM = rangeM;
        // every drone projects around the first one's home, so their UTM points share one plane
        GeoPoint origin = positions.get(0);
        for (int i = 0; i < positions.size(); i++) {
            int sender = i + 1;
            FakeRadio radio = new FakeRadio((to, payload) -> carry(sender, to, payload));
            FakeDrone d = new FakeDrone(sender, clock, origin, radio);
            d.placeAt(positions.get(i), 0, 0, "STABILIZE");
            d.setDroneCount(positions.size());
            radios.add(radio);
            drones.add(d);
        }
    }

    private void carry(int sender, int destinationId, ByteBuffer payload) {
        if (destinationId != FakeRadio.EVERYONE && (destinationId == sender || destinationId > drones.size())) {
            throw new IllegalArgumentException("drone " + sender + " cannot send to drone " + destinationId
                    + " (the swarm's drones are 1 to " + drones.size() + ")");
        }
        FakeDrone from = drone(sender);
        for (FakeDrone to : drones) {
            boolean addressed = destinationId == FakeRadio.EVERYONE || destinationId == to.droneId();
            if (to != from && addressed && from.state().utm().distance3dM(to.state().utm()) <= rangeM) {
                radios.get(to.droneId() - 1).deliver(new Datagram(sender, clock.nowNanos(), payload));
            }
        }
    }

    /** Makes the protocol on every drone and calls its {@code start()}, in drone order. */
    public void start() {
        if (!onDrone.isEmpty()) {
            throw new IllegalStateException("already started");
        }
        for (FakeDrone d : drones) {
            onDrone.add(protocol.create(d));
        }
        onDrone.forEach(DroneProtocol::start);
    }

    /** The test begins now: every drone's {@code testStartNanos} is set and {@code testStarted()} called. */
    public void startTest() {
        requireStarted();
        drones.forEach(d -> d.setTestStartNanos(clock.nowNanos()));
        onDrone.forEach(DroneProtocol::testStarted);
    }

    /** Drone {@code id} landed and disarmed: its protocol's {@code landed()}, as the engine calls it. */
    public void land(int id) {
        requireStarted();
        FakeDrone d = drone(id);
        d.setState(new OwnState(clock.nowNanos(), d.state().position(), d.state().utm(), 0, 0,
                d.state().headingDeg(), "LAND", false, d.state().currentWaypoint()));
        onDrone.get(id - 1).landed();
    }

    /** Moves simulated time on, running the timers and order outcomes due. */
    public void advance(Duration step) {
        clock.advance(step);
    }

    /**
     * The test ends now: {@code testFinished()} on every drone, the radios go off, and each drone's figures from
     * the test's start until now, by drone number.
     */
    public Map<Integer, DroneStats> finishTest() {
        requireStarted();
        onDrone.forEach(DroneProtocol::testFinished);
        radios.forEach(r -> r.setOn(false));
        Map<Integer, DroneStats> stats = new LinkedHashMap<>();
        for (int i = 0; i < onDrone.size(); i++) {
            stats.put(i + 1, onDrone.get(i).stats(clock.nowNanos()));
        }
        return stats;
    }

    private void requireStarted() {
        if (onDrone.isEmpty()) {
            throw new IllegalStateException("start() first");
        }
    }

    /** Drone {@code id} (from 1): move it with {@link FakeDrone#placeAt}, read its orders and log. */
    public FakeDrone drone(int id) {
        return drones.get(id - 1);
    }

    /** Drone {@code id}'s radio: what it sent. */
    public FakeRadio radio(int id) {
        return radios.get(id - 1);
    }

    /** The protocol on drone {@code id}, once started. */
    public DroneProtocol protocolOn(int id) {
        requireStarted();
        return onDrone.get(id - 1);
    }

    public ManualClock clock() {
        return clock;
    }

    public int size() {
        return drones.size();
    }
}
