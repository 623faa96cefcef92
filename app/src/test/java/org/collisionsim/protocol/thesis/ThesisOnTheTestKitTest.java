package org.collisionsim.protocol.thesis;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.List;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.Protocol;
import org.collisionsim.testkit.FakeDrone;
import org.collisionsim.testkit.Swarm;
import org.junit.jupiter.api.Test;

/**
 * The built-in protocol driven by the test kit alone, as a researcher drives theirs: two drones head-on, moved by
 * the test at 10 m/s until an order holds them, exchange beacons and one of them is ordered out of the way before
 * they are within the risk distance.
 */
class ThesisOnTheTestKitTest {

    private static final GeoPoint HOME = new GeoPoint(39.48, -0.34, 0);

    @Test
    void twoHeadOnDronesOnTheKitGetAnOrderBeforeTheyMeet() throws Exception {
        Protocol thesis = new ThesisProtocolFactory().configure(null);
        GeoPoint south = at(0, 0, 20);
        GeoPoint north = at(0, 400, 20);
        Swarm swarm = new Swarm(thesis, List.of(south, north));
        swarm.drone(1).setMission(List.of(at(0, 0, 0), south, north));
        swarm.drone(2).setMission(List.of(at(0, 400, 0), north, south));
        swarm.start();
        swarm.startTest();
        double[] northingM = {0, 400};
        double minDistanceM = Double.MAX_VALUE;
        for (int step = 0; step < 400 && swarm.drone(1).orders().isEmpty() && swarm.drone(2).orders().isEmpty();
                step++) {
            northingM[0] += 1; // 10 m/s, 100 ms a step
            northingM[1] -= 1;
            fly(swarm.drone(1), northingM[0], 0);
            fly(swarm.drone(2), northingM[1], 180);
            swarm.advance(Duration.ofMillis(100));
            minDistanceM = Math.min(minDistanceM, northingM[1] - northingM[0]);
        }
        List<FakeDrone.Order> orders = swarm.drone(1).orders().isEmpty() ? swarm.drone(2).orders()
                : swarm.drone(1).orders();
        assertThat(orders).as("an order to one of the drones").isNotEmpty();
        assertThat(orders.get(0).kind()).isIn(FakeDrone.Order.Kind.STOP, FakeDrone.Order.Kind.MOVE_TO);
        assertThat(minDistanceM).as("the drones' distance when the order came").isGreaterThan(50);
        assertThat(swarm.radio(1).sent()).as("drone 1's beacons").isNotEmpty();
        assertThat(swarm.finishTest().get(1).stateTimesS()).isNotEmpty();
    }

    /**
     * A drone stopped just as AUTO moved on to its mission's last item (the landing) hovers there: the protocol must
     * send it on once the other has gone, or it hovers for ever (it did: a 6-drone run's drone 3 for three hours).
     */
    @Test
    void aDroneStoppedAtItsLastItemIsSentOnOnceTheOtherHasGone() throws Exception {
        Protocol thesis = new ThesisProtocolFactory().configure(null);
        Swarm swarm = new Swarm(thesis, List.of(at(0, 0, 20), at(0, 800, 20)));
        swarm.drone(1).setMission(List.of(at(0, 0, 0), at(0, 0, 20), at(0, 400, 20)));
        swarm.drone(2).setMission(List.of(at(0, 800, 0), at(0, 800, 20), at(0, -400, 20)));
        swarm.start();
        swarm.startTest();
        double[] northingM = {0, 800};
        int stopped = 0;
        for (int step = 0; step < 3000; step++) {
            for (int id = 1; id <= 2; id++) {
                if (id == stopped) {
                    continue;
                }
                FakeDrone d = swarm.drone(id);
                if (d.orders().stream().anyMatch(o -> o.kind() == FakeDrone.Order.Kind.STOP)) {
                    stopped = id; // it brakes where it is; AUTO had just moved on to the last item
                    d.placeAt(at(0, northingM[id - 1], 20), 0, 0, "BRAKE");
                    d.reportCurrentWaypoint(3);
                    continue;
                }
                northingM[id - 1] += id == 1 ? 1 : -1; // 10 m/s, 100 ms a step
                d.placeAt(at(0, northingM[id - 1], 20), 10, id == 1 ? 0 : 180, "AUTO");
                d.reportCurrentWaypoint(2);
            }
            swarm.advance(Duration.ofMillis(100));
            if (stopped != 0 && swarm.drone(stopped).orders().stream()
                    .anyMatch(o -> o.kind() == FakeDrone.Order.Kind.RESUME_MISSION)) {
                break;
            }
        }
        assertThat(stopped).as("a drone stood still for the other").isPositive();
        assertThat(swarm.drone(stopped).orders()).extracting(FakeDrone.Order::kind)
                .as("its orders").contains(FakeDrone.Order.Kind.RESUME_MISSION);
    }

    /** The drone {@code northM} north of HOME at 20 m, in its mission towards waypoint 2 at 10 m/s. */
    private static void fly(FakeDrone d, double northM, double headingDeg) {
        d.placeAt(at(0, northM, 20), 10, headingDeg, "AUTO");
        d.reportCurrentWaypoint(2);
    }

    private static GeoPoint at(double eastM, double northM, double altM) {
        return FakeDrone.offset(HOME, eastM, northM, altM);
    }
}
