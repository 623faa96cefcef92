package lab.neighbours;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.time.Duration;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.testkit.FakeDrone;
import org.collisionsim.testkit.Swarm;
import org.junit.jupiter.api.Test;

/** The protocol on the test kit: two drones that come within 150 m of each other for a while, then part. */
class NeighboursTest {

    private static final GeoPoint HOME = new GeoPoint(39.48, -0.34, 0);

    @Test
    void twoDronesPassingEachOtherAreNearOnceForAsLongAsTheyAreWithin150m() throws Exception {
        Swarm swarm = new Swarm(new NeighboursFactory().configure(null), List.of(at(0), at(400)));
        swarm.start();
        swarm.startTest();
        // drone 1 flies north at 10 m/s past drone 2, which hovers 400 m north: within 150 m from 250 m to 550 m
        for (int s = 1; s <= 80; s++) {
            swarm.drone(1).placeAt(at(10 * s), 10, 0, "AUTO");
            swarm.advance(Duration.ofSeconds(1));
        }
        swarm.land(2); // its flight is over: it says no more hellos
        swarm.advance(Duration.ofSeconds(10));
        Map<Integer, DroneStats> stats = swarm.finishTest();
        assertEquals(81L, stats.get(2).counters().get("hellosSent"));
        for (int id = 1; id <= 2; id++) {
            assertEquals(1L, stats.get(id).counters().get("encounters"), "drone " + id + "'s encounters");
        }
        // drone 1 hears drone 2's hello of the same second; the 300 m of overlap last 30 s, give or take a tick
        assertEquals(30, stats.get(1).stateTimesS().get("NEAR"), 1.0);
        assertEquals(90, stats.get(1).stateTimesS().get(DroneStats.NORMAL), 1e-9); // the whole test
        assertEquals(91L, stats.get(1).counters().get("hellosSent"));
        assertEquals(List.of("drone 1: another drone is near"), swarm.drone(1).logLines());
    }

    private static GeoPoint at(double northM) {
        return FakeDrone.offset(HOME, 0, northM, 20);
    }
}
