package lab.layers;

import java.nio.ByteBuffer;
import java.time.Duration;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import org.collisionsim.api.Datagram;
import org.collisionsim.api.DroneContext;
import org.collisionsim.api.DroneProtocol;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.Manoeuvre;
import org.collisionsim.api.OrderOutcome;
import org.collisionsim.api.Overlay;
import org.collisionsim.api.OwnState;
import org.collisionsim.api.ProtocolView;
import org.collisionsim.api.Timer;
import org.collisionsim.api.UtmPoint;

/**
 * The protocol on one drone. Every method runs on the run's loop thread, one at a time: no locks needed.
 *
 * <p>Every beacon period it reads the beacons that arrived, works out its layer and broadcasts its own beacon. A
 * higher-id drone is counted once it is within {@code climbWithinM} (horizontally) and stays counted until it is
 * beyond {@code backBeyondM}; the layer is 0 with none counted, else one above the highest layer among them. Only
 * higher ids count, so the highest id flies its mission and the layers settle from it down.
 *
 * <p>A new layer is flown at once: a {@code changeAltitude} given during the climb to the old layer takes over from
 * it (docs/protocols.md, "Orders"), and the old one's arrival, which then ends REFUSED, is no longer looked at.
 */
final class AltitudeLayers implements DroneProtocol {

    static final String LAYERED = "LAYERED";
    /** id, UTM easting, northing and altitude, layer. */
    private static final int BEACON_BYTES = 4 + 3 * 8 + 4;
    /** A drone not heard for this long is forgotten: it landed, or the radio no longer reaches it. */
    private static final long FORGET_NANOS = Duration.ofSeconds(2).toNanos();

    /** The last beacon of a drone: where it was, its layer, when it arrived. */
    private record Heard(double eastingM, double northingM, int layer, long atNanos) {
    }

    private final DroneContext drone;
    private final Duration period;
    private final double climbWithinM;
    private final double backBeyondM;
    private final double spacingM;
    private final Map<Integer, Heard> heard = new TreeMap<>();
    private final Set<Integer> counted = new TreeSet<>();
    private final Map<String, Long> stateNanos = new LinkedHashMap<>();
    private double missionAltM;
    private int layer;
    private int maxLayer;
    /** The last altitude order (null before the first) and how it arrived (null while under way). */
    private Manoeuvre climb;
    private OrderOutcome arrival;
    private long layerChanges;
    private long beaconsSent;
    private long beaconsHeard;
    private long since;
    private Timer beacons;

    AltitudeLayers(DroneContext drone, Duration period, double climbWithinM, double backBeyondM, double spacingM) {
        this.drone = drone;
        this.period = period;
        this.climbWithinM = climbWithinM;
        this.backBeyondM = backBeyondM;
        this.spacingM = spacingM;
    }

    @Override
    public void testStarted() {
        missionAltM = drone.mission().get(1).position().altM(); // its first waypoint (seq 0 is home)
        since = drone.testStartNanos();
        stateNanos.put(DroneStats.NORMAL, 0L);
        stateNanos.put(LAYERED, 0L);
        beacons = drone.every(period, this::tick);
    }

    @Override
    public void landed() {
        beacons.cancel();
    }

    private void tick() {
        OwnState me = drone.state();
        if (!me.hasPosition()) {
            return;
        }
        for (Datagram d : drone.radio().receive()) {
            ByteBuffer b = d.payload();
            if (b.remaining() == BEACON_BYTES) {
                heard.put(b.getInt(0), new Heard(b.getDouble(4), b.getDouble(12), b.getInt(28), d.receivedNanos()));
                beaconsHeard++;
            }
        }
        UtmPoint p = me.utm();
        int next = layerAt(p, drone.nowNanos());
        if (next != layer) {
            changeLayer(next);
        }
        ByteBuffer beacon = ByteBuffer.allocate(BEACON_BYTES).putInt(drone.droneId()).putDouble(p.eastingM())
                .putDouble(p.northingM()).putDouble(p.altM()).putInt(layer).flip();
        if (drone.radio().send(beacon)) {
            beaconsSent++;
        }
    }

    /** Updates the drones counted: 0 when none is, else one above the highest layer among them. */
    private int layerAt(UtmPoint p, long now) {
        heard.values().removeIf(h -> now - h.atNanos() > FORGET_NANOS);
        counted.removeIf(id -> !heard.containsKey(id) || distanceM(p, heard.get(id)) > backBeyondM);
        heard.forEach((id, h) -> {
            if (id > drone.droneId() && distanceM(p, h) < climbWithinM) {
                counted.add(id);
            }
        });
        return counted.stream().mapToInt(id -> heard.get(id).layer() + 1).max().orElse(0);
    }

    private static double distanceM(UtmPoint p, Heard h) {
        return Math.hypot(h.eastingM() - p.eastingM(), h.northingM() - p.northingM());
    }

    private void changeLayer(int next) {
        account();
        layer = next;
        maxLayer = Math.max(maxLayer, next);
        layerChanges++;
        drone.log(String.format(Locale.ROOT, "layer %d, counting drones %s: altitude %.1f m", next, counted,
                altitudeM(next)));
        Manoeuvre order = drone.changeAltitude(altitudeM(next));
        climb = order;
        arrival = null;
        order.arrived().thenAccept(outcome -> arrived(order, outcome));
    }

    /** A climb ended: DONE there, or REFUSED or TIMED_OUT (the engine logs why); only the last one counts. */
    private void arrived(Manoeuvre order, OrderOutcome outcome) {
        if (order == climb) {
            account();
            arrival = outcome;
        }
    }

    private double altitudeM(int layerNo) {
        return missionAltM + layerNo * spacingM;
    }

    /** NORMAL: in layer 0 and arrived at the mission's altitude (or never left it). */
    private String state() {
        boolean arrived = climb == null || arrival != null && arrival.done();
        return layer == 0 && arrived ? DroneStats.NORMAL : LAYERED;
    }

    /** Adds the time since the last change to the state it was in, before a change. */
    private void account() {
        long now = drone.nowNanos();
        stateNanos.merge(state(), now - since, Long::sum);
        since = now;
    }

    @Override
    public ProtocolView view(long nowNanos) {
        OwnState me = drone.state();
        List<Overlay> circle = me.hasPosition()
                ? List.of(new Overlay(Overlay.Kind.CIRCLE, "climb distance", List.of(me.position()), climbWithinM))
                : List.of();
        int highest = counted.stream().max(Comparator.comparingInt(id -> heard.get(id).layer())).orElse(-1);
        return new ProtocolView(state(), highest, circle);
    }

    @Override
    public DroneStats stats(long untilNanos) {
        Map<String, Long> nanos = new LinkedHashMap<>(stateNanos);
        nanos.merge(state(), Math.max(0, untilNanos - since), Long::sum);
        Map<String, Double> times = new LinkedHashMap<>();
        nanos.forEach((name, n) -> times.put(name, n / 1e9));
        Map<String, Long> counters = new LinkedHashMap<>();
        counters.put("layerChanges", layerChanges);
        counters.put("beaconsSent", beaconsSent);
        counters.put("beaconsHeard", beaconsHeard);
        Map<String, Double> measures = new LinkedHashMap<>();
        measures.put("maxLayer", (double) maxLayer);
        // at the end in layer 0 and arrived at the mission's altitude (or it never climbed)
        measures.put("backAtMissionAltitude", state().equals(DroneStats.NORMAL) ? 1.0 : 0.0);
        return new DroneStats(times, counters, measures);
    }
}
