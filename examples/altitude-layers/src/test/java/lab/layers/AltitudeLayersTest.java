package lab.layers;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.OrderOutcome;
import org.collisionsim.testkit.FakeDrone;
import org.collisionsim.testkit.FakeDrone.Order;
import org.collisionsim.testkit.Swarm;
import org.junit.jupiter.api.Test;

/** The protocol on the test kit: drones the test moves, their altitude orders and how they end. */
class AltitudeLayersTest {

    private static final GeoPoint HOME = new GeoPoint(39.48, -0.34, 0);
    /** The missions' altitude: each drone's first waypoint. */
    private static final double MISSION_M = 20;
    private static final Duration TICK = Duration.ofMillis(100);

    @Test
    void inAHeadOnPassTheLowerIdClimbsWithin100mAndComesBackBeyond120m() throws Exception {
        Swarm swarm = swarm(at(0), at(400));
        // both fly at 10 m/s, towards each other: 100 m apart at 15 s, level at 20 s, 120 m apart at 26 s
        fly(swarm, 0, 14.8, t -> new double[] {10 * t, 400 - 10 * t});
        assertEquals(List.of(), altitudes(swarm.drone(1)));
        fly(swarm, 14.8, 15.5, t -> new double[] {10 * t, 400 - 10 * t});
        assertEquals(List.of(MISSION_M + 5), altitudes(swarm.drone(1)));
        swarm.drone(1).arrive(OrderOutcome.DONE);
        fly(swarm, 15.5, 25.9, t -> new double[] {10 * t, 400 - 10 * t});
        assertEquals(List.of(MISSION_M + 5), altitudes(swarm.drone(1)), "nothing changes until 120 m");
        fly(swarm, 25.9, 26.5, t -> new double[] {10 * t, 400 - 10 * t});
        assertEquals(List.of(MISSION_M + 5, MISSION_M), altitudes(swarm.drone(1)));
        swarm.drone(1).arrive(OrderOutcome.DONE);
        swarm.advance(TICK);

        Map<Integer, DroneStats> stats = swarm.finishTest();
        assertEquals(List.of(), swarm.drone(2).orders(), "the higher id never climbs");
        assertEquals(1.0, stats.get(1).measures().get("maxLayer"));
        assertEquals(2L, stats.get(1).counters().get("layerChanges"));
        for (int id = 1; id <= 2; id++) {
            assertEquals(1.0, stats.get(id).measures().get("backAtMissionAltitude"), "drone " + id);
        }
        // layered from its order at 15.2 s (the beacon of 15.0 s, 98 m away) to its arrival back at 26.5 s
        assertEquals(11.3, stats.get(1).stateTimesS().get(AltitudeLayers.LAYERED), 1e-9);
        assertEquals(26.6, stats.get(1).stateTimesS().values().stream().mapToDouble(s -> s).sum(), 1e-9);
        assertEquals(List.of("drone 1: layer 1, counting drones [2]: altitude 25.0 m",
                "drone 1: layer 0, counting drones []: altitude 20.0 m"), swarm.drone(1).logLines());
    }

    @Test
    void betweenTheTwoDistancesNothingChanges() throws Exception {
        Swarm swarm = swarm(at(0), at(110));
        fly(swarm, 0, 10, t -> new double[] {0, 110});
        assertEquals(List.of(), altitudes(swarm.drone(1)), "at 110 m it is not counted yet");
        fly(swarm, 10, 11, t -> new double[] {0, 95});
        assertEquals(List.of(MISSION_M + 5), altitudes(swarm.drone(1)));
        swarm.drone(1).arrive(OrderOutcome.DONE);
        fly(swarm, 11, 40, t -> new double[] {0, 115});
        assertEquals(List.of(MISSION_M + 5), altitudes(swarm.drone(1)), "at 115 m it stays counted");
        fly(swarm, 40, 41, t -> new double[] {0, 125});
        assertEquals(List.of(MISSION_M + 5, MISSION_M), altitudes(swarm.drone(1)));
    }

    @Test
    void fourDronesWithinRangeEndInOneLayerEachByTheirIds() throws Exception {
        Swarm swarm = swarm(FakeDrone.offset(HOME, 0, 0, MISSION_M), FakeDrone.offset(HOME, 40, 0, MISSION_M),
                FakeDrone.offset(HOME, 0, 40, MISSION_M), FakeDrone.offset(HOME, 40, 40, MISSION_M));
        swarm.advance(Duration.ofSeconds(2));
        // the layers settle from the highest id down, each change ordered at once
        assertEquals("drone 1: layer 3, counting drones [2, 3, 4]: altitude 35.0 m",
                swarm.drone(1).logLines().get(2));
        for (int s = 0; s < 20; s++) {
            for (int id = 1; id <= 4; id++) {
                swarm.drone(id).arrive(OrderOutcome.DONE);
            }
            swarm.advance(TICK);
        }
        Map<Integer, DroneStats> stats = swarm.finishTest();
        // drone 1 went to layer 1, 2, then 3 as the layers above it settled; drone 2 to 1, then 2
        Map<Integer, List<Double>> ordered = Map.of(1, List.of(25.0, 30.0, 35.0), 2, List.of(25.0, 30.0),
                3, List.of(25.0), 4, List.of());
        for (int id = 1; id <= 4; id++) {
            assertEquals(ordered.get(id), altitudes(swarm.drone(id)), "drone " + id + "'s altitude orders");
            assertEquals(4 - id, stats.get(id).measures().get("maxLayer"), "drone " + id + "'s layer");
            assertEquals(id == 4 ? 1.0 : 0.0, stats.get(id).measures().get("backAtMissionAltitude"));
        }
    }

    @Test
    void aSupersededOrRefusedArrivalEndsTheClimbAndLeavesTheDroneLayered() throws Exception {
        Swarm swarm = swarm(at(0), at(90));
        swarm.advance(Duration.ofSeconds(1));
        assertEquals(List.of(MISSION_M + 5), altitudes(swarm.drone(1)));
        // another order (the engine's, say) comes before the arrival: it ends the climb REFUSED
        swarm.drone(1).stop();
        swarm.advance(Duration.ofSeconds(1));
        assertEquals(List.of(MISSION_M + 5), altitudes(swarm.drone(1)), "the same layer is not ordered again");
        // the descent is refused by the flight controller: its arrival too
        swarm.drone(1).answerOrdersWith(new OrderOutcome(OrderOutcome.Status.REFUSED, "DENIED"));
        fly(swarm, 2, 3, t -> new double[] {0, 130});
        assertEquals(List.of(MISSION_M + 5, MISSION_M), altitudes(swarm.drone(1)));
        swarm.advance(Duration.ofSeconds(1));

        DroneStats one = swarm.finishTest().get(1);
        assertEquals(0.0, one.measures().get("backAtMissionAltitude"));
        assertEquals(1.0, one.measures().get("maxLayer"));
        assertTrue(one.stateTimesS().get(AltitudeLayers.LAYERED) > 3, "layered since its first climb");
    }

    /** Drones at these points, on missions at {@link #MISSION_M}, their protocol started and the test begun. */
    private static Swarm swarm(GeoPoint... positions) throws Exception {
        Swarm swarm = new Swarm(new AltitudeLayersFactory().configure(null), List.of(positions));
        for (int id = 1; id <= swarm.size(); id++) {
            swarm.drone(id).setMission(List.of(HOME, FakeDrone.offset(HOME, 1000, 0, MISSION_M)));
        }
        swarm.start();
        swarm.startTest();
        return swarm;
    }

    private interface Route {
        /** The drones' northings (metres) at {@code t} seconds. */
        double[] northM(double t);
    }

    /** Moves the drones along {@code route} from {@code fromS} to {@code toS}, a tick at a time. */
    private static void fly(Swarm swarm, double fromS, double toS, Route route) {
        for (long ms = Math.round(fromS * 1000); ms < Math.round(toS * 1000); ms += TICK.toMillis()) {
            double[] north = route.northM((ms + TICK.toMillis()) / 1000.0);
            for (int i = 0; i < north.length; i++) {
                swarm.drone(i + 1).placeAt(at(north[i]), 10, 0, "AUTO");
            }
            swarm.advance(TICK);
        }
    }

    private static List<Double> altitudes(FakeDrone drone) {
        return drone.orders().stream().filter(o -> o.kind() == Order.Kind.CHANGE_ALTITUDE).map(Order::value).toList();
    }

    private static GeoPoint at(double northM) {
        return FakeDrone.offset(HOME, 0, northM, MISSION_M);
    }
}
