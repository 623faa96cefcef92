package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.function.DoubleSupplier;
import org.collisionsim.api.ConfiguredProtocol;
import org.collisionsim.api.DroneContext;
import org.collisionsim.api.DroneProtocol;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.OrderOutcome;
import org.collisionsim.api.OwnState;
import org.collisionsim.api.Timer;
import org.collisionsim.api.Waypoint;
import org.collisionsim.report.RunResult;

/**
 * A protocol that tries the 3-D and precise orders on drone 1 while it cruises its first long leg (the thesis'
 * 1-perpendicular: 1.5 km east at 10 m/s), one after the other, and reports what it measured as the drone's
 * measures; a step that fails ends the probe and says which in {@code failedStep}. Drone 2 only flies.
 *
 * <ol>
 * <li>changeAltitude(+6 m), then 1 s into that climb changeAltitude(+10 m), which takes over: the first's arrival, the
 * time to arrive, the item before and after, then the largest altitude error over the next 10 s;</li>
 * <li>setVelocity(4 north, 0, 1 up) held for 14 s (past ArduCopter's 3 s velocity timeout): the mean velocity over
 * its last 4 s, and the climb the drone reports then;</li>
 * <li>flyTo 40 m north and 5 m down: the time to arrive and the distance then;</li>
 * <li>setCurrentWaypoint(1) out of the mission, then resumeMission: does it fly back to item 1; then
 * setCurrentWaypoint(2) in the mission: does it turn on at once.</li>
 * </ol>
 */
public final class OrdersProbe implements DroneProtocol {

    static final String NAME = "orders-probe";
    private static final Duration TICK = Duration.ofMillis(500);

    private final DroneContext drone;
    private final Map<String, Double> measures = new LinkedHashMap<>();
    private Timer ticker;
    private boolean started;

    public static ConfiguredProtocol configured() {
        return new ConfiguredProtocol(NAME, Map.of(), false, OrdersProbe::new);
    }

    private OrdersProbe(DroneContext drone) {
        this.drone = drone;
    }

    @Override
    public void testStarted() {
        if (drone.droneId() != 1) {
            return;
        }
        // once it cruises towards item 2 (the leg's end)
        ticker = drone.every(TICK, () -> {
            OwnState s = drone.state();
            if (!started && "AUTO".equals(s.mode()) && s.currentWaypoint() == 2 && s.groundSpeedMps() > 9) {
                started = true;
                ticker.cancel();
                changeAltitude();
            }
        });
    }

    private void changeAltitude() {
        OwnState s = drone.state();
        double first = waypoint(2).position().altM() + 6;
        double target = first + 4;
        long t0 = drone.nowNanos();
        measures.put("altitudeItemBefore", (double) s.currentWaypoint());
        // a second altitude order 1 s into the climb takes over from the first
        drone.changeAltitude(first).arrived().thenAccept(o -> measures.put("altitudeFirstSuperseded",
                o.status() == OrderOutcome.Status.REFUSED ? 1.0 : 0.0));
        drone.after(Duration.ofSeconds(1), () -> drone.changeAltitude(target).arrived().thenAccept(o -> {
            if (!check("changeAltitude", o)) {
                return;
            }
            measures.put("altitudeS", (drone.nowNanos() - t0) / 1e9);
            measures.put("altitudeItemAfter", (double) drone.state().currentWaypoint());
            measures.put("altitudeModeAuto", "AUTO".equals(drone.state().mode()) ? 1.0 : 0.0);
            worstOver(Duration.ofSeconds(10), () -> Math.abs(drone.state().position().altM() - target),
                    "altitudeHeldErrM", this::velocity);
        }));
    }

    private void velocity() {
        drone.setVelocity(4, 0, 1).thenAccept(o -> {
            if (!check("setVelocity", o)) {
                return;
            }
            // from 10 m/s east, ArduCopter's 1 m/s² takes 10 s to stop: measured over seconds 10 to 14
            drone.after(Duration.ofSeconds(10), () -> {
                OwnState from = drone.state();
                drone.after(Duration.ofSeconds(4), () -> {
                    OwnState to = drone.state();
                    double s = (to.positionNanos() - from.positionNanos()) / 1e9;
                    measures.put("velocityNorthMps", (to.utm().northingM() - from.utm().northingM()) / s);
                    measures.put("velocityEastMps", (to.utm().eastingM() - from.utm().eastingM()) / s);
                    measures.put("velocityUpMps", (to.position().altM() - from.position().altM()) / s);
                    measures.put("velocityClimbMps", to.climbMps());
                    measures.put("velocityModeGuided", "GUIDED".equals(to.mode()) ? 1.0 : 0.0);
                    flyTo();
                });
            });
        });
    }

    private void flyTo() {
        OwnState s = drone.state();
        GeoPoint p = s.position();
        GeoPoint target = drone.toGeo(new org.collisionsim.api.UtmPoint(s.utm().eastingM(), s.utm().northingM() + 40,
                p.altM() - 5, s.utm().zone(), s.utm().south()));
        long t0 = drone.nowNanos();
        drone.flyTo(target).arrived().thenAccept(o -> {
            if (!check("flyTo", o)) {
                return;
            }
            measures.put("flyToS", (drone.nowNanos() - t0) / 1e9);
            OwnState now = drone.state();
            measures.put("flyToDistanceM", Math.hypot(Math.hypot(now.utm().eastingM() - drone.toUtm(target).eastingM(),
                    now.utm().northingM() - drone.toUtm(target).northingM()), now.position().altM() - target.altM()));
            currentWaypoint();
        });
    }

    private void currentWaypoint() {
        GeoPoint first = waypoint(1).position();
        drone.setCurrentWaypoint(1).thenCompose(o -> {
            check("setCurrentWaypoint(1)", o);
            measures.put("currentOutOfMission", (double) drone.state().currentWaypoint());
            return drone.resumeMission();
        }).thenAccept(o -> {
            if (!check("resumeMission", o)) {
                return;
            }
            double d0 = distanceTo(first);
            drone.after(Duration.ofSeconds(5), () -> {
                measures.put("backTowardsItem1M", d0 - distanceTo(first));
                drone.setCurrentWaypoint(2).thenAccept(o2 -> {
                    if (check("setCurrentWaypoint(2)", o2)) {
                        measures.put("currentInMission", (double) drone.state().currentWaypoint());
                    }
                });
            });
        });
    }

    private double distanceTo(GeoPoint p) {
        OwnState s = drone.state();
        return Math.hypot(s.utm().eastingM() - drone.toUtm(p).eastingM(), s.utm().northingM() - drone.toUtm(p).northingM());
    }

    /** The largest of {@code error} sampled every 0.2 s over {@code window}, as {@code name}; then {@code next}. */
    private void worstOver(Duration window, DoubleSupplier error, String name, Runnable next) {
        double[] worst = {0};
        Timer sample = drone.every(Duration.ofMillis(200), () -> worst[0] = Math.max(worst[0], error.getAsDouble()));
        drone.after(window, () -> {
            sample.cancel();
            measures.put(name, worst[0]);
            next.run();
        });
    }

    private boolean check(String step, OrderOutcome o) {
        if (!o.done()) {
            drone.log("orders probe: " + step + " " + o);
            measures.putIfAbsent("failedStep", (double) measures.size());
            return false;
        }
        return true;
    }

    private Waypoint waypoint(int seq) {
        return drone.mission().stream().filter(w -> w.seq() == seq).findFirst().orElseThrow();
    }

    @Override
    public DroneStats stats(long untilNanos) {
        return new DroneStats(Map.of(), Map.of(), measures);
    }

    /** What the probe must have measured on drone 1, on any vehicle. */
    public static void assertMeasured(RunResult r, Object log) {
        assertThat(r.outcome()).as("%s", log).isEqualTo("completed");
        Map<String, Double> m = r.drones().get(0).measures();
        System.out.println("orders probe on " + r.backend() + ": " + m); // the figures docs/protocols.md quotes
        assertThat(m).as("%s", log).doesNotContainKey("failedStep").containsKey("currentInMission");
        // changeAltitude: within the mission, at the same item, held
        assertThat(m.get("altitudeItemBefore")).isEqualTo(2.0);
        assertThat(m.get("altitudeItemAfter")).isEqualTo(2.0);
        assertThat(m.get("altitudeFirstSuperseded")).as("the first climb's arrival").isEqualTo(1.0);
        assertThat(m.get("altitudeModeAuto")).isEqualTo(1.0);
        assertThat(m.get("altitudeS")).as("10 m at up to 2.5 m/s").isBetween(3.0, 12.0);
        assertThat(m.get("altitudeHeldErrM")).as("held within 1 m").isLessThanOrEqualTo(1.0);
        // setVelocity, held past ArduCopter's 3 s timeout
        assertThat(m.get("velocityNorthMps")).isCloseTo(4.0, within(0.4));
        assertThat(m.get("velocityEastMps")).isCloseTo(0.0, within(0.4));
        assertThat(m.get("velocityUpMps")).isCloseTo(1.0, within(0.2));
        assertThat(m.get("velocityClimbMps")).as("the climb the drone reports, positive up").isCloseTo(1.0, within(0.3));
        assertThat(m.get("velocityModeGuided")).isEqualTo(1.0);
        // flyTo: arrived means there and settled
        assertThat(m.get("flyToS")).isBetween(5.0, 40.0);
        assertThat(m.get("flyToDistanceM")).isLessThanOrEqualTo(1.0);
        // setCurrentWaypoint out of the mission, then in it
        assertThat(m.get("currentOutOfMission")).isEqualTo(1.0);
        assertThat(m.get("backTowardsItem1M")).as("flew back towards item 1").isGreaterThan(5.0);
        assertThat(m.get("currentInMission")).isEqualTo(2.0);
    }
}
