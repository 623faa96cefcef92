package org.collisionsim.protocol.thesis;

import java.nio.ByteBuffer;
import java.time.Duration;
import org.collisionsim.api.DroneContext;
import org.collisionsim.api.Timer;

/**
 * Beaconing x (SPEC §2): every beacon period, broadcasts this drone's next beacon on its radio, on the dot or a
 * random 0 .. jitter later (drawn from the drone's seeded random numbers).
 */
public final class Beaconing implements AutoCloseable {

    private final DroneContext drone;
    private final BeaconPlanner planner;
    private final ByteBuffer buffer = ByteBuffer.allocate(BeaconCodec.MAX_BYTES);
    private long sent;
    private Timer task;
    private boolean closed;
    private volatile TimedBeacon lastSent;

    private Beaconing(DroneContext drone, BeaconPlanner planner) {
        this.drone = drone;
        this.planner = planner;
    }

    public static Beaconing start(BeaconPlanner planner, DroneContext drone, Duration period, Duration jitter) {
        Beaconing b = new Beaconing(drone, planner);
        long jitterNanos = jitter.toNanos();
        b.task = drone.every(period, jitterNanos == 0 ? b::sendOne
                : () -> drone.after(Duration.ofNanos(drone.random().nextLong(jitterNanos + 1)), b::sendOne));
        return b;
    }

    public static Beaconing start(BeaconPlanner planner, DroneContext drone, ProtocolConfig config) {
        return start(planner, drone, config.beaconPeriod(), config.beaconJitter());
    }

    public long sent() {
        return sent;
    }

    /** The last beacon sent and when, or null before the first: the detector's own beacon. */
    public TimedBeacon lastSent() {
        return lastSent;
    }

    private void sendOne() {
        if (closed) {
            return; // a jittered beacon still pending when beaconing stopped
        }
        long now = drone.nowNanos();
        Beacon beacon = planner.next(now);
        BeaconCodec.encode(beacon, buffer);
        // A beacon the radio did not send is one lost beacon, as on a real radio: the period goes on.
        if (drone.radio().send(buffer)) {
            sent++;
            lastSent = new TimedBeacon(beacon, now);
        }
    }

    @Override
    public void close() {
        closed = true;
        if (task != null) {
            task.cancel();
        }
    }
}
