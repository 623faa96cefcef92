package lab.neighbours;

import java.nio.ByteBuffer;
import java.time.Duration;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.Datagram;
import org.collisionsim.api.DroneContext;
import org.collisionsim.api.DroneProtocol;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.Overlay;
import org.collisionsim.api.OwnState;
import org.collisionsim.api.ProtocolView;
import org.collisionsim.api.Timer;
import org.collisionsim.api.UtmPoint;

/** The protocol on one drone. Every method runs on the run's loop thread, one at a time: no locks needed. */
final class Neighbours implements DroneProtocol {

    private final DroneContext drone;
    private final Duration period;
    private final double nearM;
    /** The last position heard from each other drone (UTM easting, northing). */
    private final Map<Integer, double[]> heard = new HashMap<>();
    private boolean near;
    private long since;
    private long nearNanos;
    private long encounters;
    private long sent;
    private Timer hellos;

    Neighbours(DroneContext drone, Duration period, double nearM) {
        this.drone = drone;
        this.period = period;
        this.nearM = nearM;
    }

    @Override
    public void testStarted() {
        since = drone.nowNanos();
        hellos = drone.every(period, this::tick);
    }

    /** Its flight is over: no more hellos (the others may still be flying). */
    @Override
    public void landed() {
        hellos.cancel();
    }

    private void tick() {
        OwnState me = drone.state();
        if (!me.hasPosition()) {
            return;
        }
        UtmPoint p = me.utm();
        ByteBuffer hello = ByteBuffer.allocate(16).putDouble(p.eastingM()).putDouble(p.northingM()).flip();
        if (drone.radio().send(hello)) {
            sent++;
        }
        for (Datagram d : drone.radio().receive()) {
            ByteBuffer b = d.payload();
            heard.put(d.senderId(), new double[] {b.getDouble(0), b.getDouble(8)});
        }
        boolean nowNear = heard.values().stream()
                .anyMatch(q -> Math.hypot(q[0] - p.eastingM(), q[1] - p.northingM()) < nearM);
        long now = drone.nowNanos();
        if (near) {
            nearNanos += now - since;
        }
        if (nowNear && !near) {
            encounters++;
            drone.log("another drone is near");
        }
        near = nowNear;
        since = now;
    }

    @Override
    public ProtocolView view(long nowNanos) {
        OwnState me = drone.state();
        List<Overlay> circle = me.hasPosition()
                ? List.of(new Overlay(Overlay.Kind.CIRCLE, "near distance", List.of(me.position()), nearM))
                : List.of();
        return new ProtocolView(near ? "NEAR" : "ALONE", -1, circle);
    }

    @Override
    public DroneStats stats(long untilNanos) {
        Map<String, Double> times = new LinkedHashMap<>();
        // it never touches the flight: all of it is normal (the battery's "normal" column), NEAR a part of it
        times.put(DroneStats.NORMAL, (untilNanos - drone.testStartNanos()) / 1e9);
        times.put("NEAR", nearNanos / 1e9);
        Map<String, Long> counters = new LinkedHashMap<>();
        counters.put("encounters", encounters);
        counters.put("hellosSent", sent);
        return new DroneStats(times, counters);
    }
}
