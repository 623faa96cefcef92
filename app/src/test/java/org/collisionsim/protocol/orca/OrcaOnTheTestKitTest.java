package org.collisionsim.protocol.orca;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.Protocol;
import org.collisionsim.testkit.FakeDrone;
import org.collisionsim.testkit.FakeDrone.Order;
import org.collisionsim.testkit.Swarm;
import org.junit.jupiter.api.Test;

/**
 * The ORCA plug-in on the test kit: two drones head-on, moved by the test as a flight controller would (along the
 * mission in AUTO, at the ordered velocity after a velocity order), step by step.
 */
class OrcaOnTheTestKitTest {

    private static final GeoPoint HOME = new GeoPoint(39.48, -0.34, 0);
    private static final double SPEED = 10;
    private static final double STEP_S = 0.1;

    @Test
    void twoHeadOnDronesTurnOppositeWaysAndBothResumeOnceTheyPassed() throws Exception {
        Protocol orca = new OrcaFactory().configure(null);
        Swarm swarm = new Swarm(orca, List.of(at(0, 0, 0), at(0, 400, 0)));
        // drone 1 flies north from 0 to 400 m, drone 2 south from 400 to 0; both 20 m up
        double[][] pos = {{0, 100}, {0, 300}};
        double[][] target = {{0, 400}, {0, 0}};
        swarm.drone(1).setMission(List.of(at(0, 0, 0), at(0, 400, 20)));
        swarm.drone(2).setMission(List.of(at(0, 400, 0), at(0, 0, 20)));
        for (int id = 1; id <= 2; id++) {
            swarm.drone(id).setPlannedSpeedMps(SPEED);
        }
        double[][] vel = new double[2][2];
        place(swarm, pos, vel);
        for (int id = 1; id <= 2; id++) {
            swarm.drone(id).reportCurrentWaypoint(1);
        }
        swarm.start();
        swarm.startTest();

        double minDistance = Double.POSITIVE_INFINITY;
        for (int step = 0; step < 300; step++) {
            for (int i = 0; i < 2; i++) {
                FakeDrone d = swarm.drone(i + 1);
                Order last = d.orders().isEmpty() ? null : d.orders().get(d.orders().size() - 1);
                if (last != null && last.kind() == Order.Kind.SET_VELOCITY) {
                    vel[i][0] = last.velocity().eastMps();
                    vel[i][1] = last.velocity().northMps();
                } else {
                    double de = target[i][0] - pos[i][0];
                    double dn = target[i][1] - pos[i][1];
                    double l = Math.hypot(de, dn);
                    vel[i][0] = SPEED * de / l;
                    vel[i][1] = SPEED * dn / l;
                }
                pos[i][0] += vel[i][0] * STEP_S;
                pos[i][1] += vel[i][1] * STEP_S;
            }
            place(swarm, pos, vel);
            minDistance = Math.min(minDistance, Math.hypot(pos[0][0] - pos[1][0], pos[0][1] - pos[1][1]));
            swarm.advance(Duration.ofMillis(100));
        }

        List<Order> one = swarm.drone(1).orders();
        List<Order> two = swarm.drone(2).orders();
        Order firstOne = one.stream().filter(o -> o.kind() == Order.Kind.SET_VELOCITY).findFirst().orElseThrow();
        Order firstTwo = two.stream().filter(o -> o.kind() == Order.Kind.SET_VELOCITY).findFirst().orElseThrow();
        assertThat(firstOne.velocity().eastMps()).as("drone 1 turns east").isGreaterThan(0.3);
        assertThat(firstTwo.velocity().eastMps()).as("drone 2 turns west").isLessThan(-0.3);
        assertThat(firstOne.velocity().upMps()).isZero();
        assertThat(one.get(one.size() - 1).kind()).as("drone 1 back on its mission").isEqualTo(Order.Kind.RESUME_MISSION);
        assertThat(two.get(two.size() - 1).kind()).as("drone 2 back on its mission").isEqualTo(Order.Kind.RESUME_MISSION);
        assertThat(pos[0][1]).as("drone 1 passed drone 2").isGreaterThan(pos[1][1] + 50);
        assertThat(minDistance).as("kept the combined radius, less a little for the lag").isGreaterThan(7);
        assertThat(swarm.protocolOn(1).holding()).isFalse();

        Map<Integer, DroneStats> stats = swarm.finishTest();
        for (int id = 1; id <= 2; id++) {
            DroneStats s = stats.get(id);
            assertThat(s.counters().get("engagements")).isEqualTo(1);
            assertThat(s.counters().get("velocityOrders")).isPositive();
            assertThat(s.counters().get("beaconsHeard")).isPositive();
            assertThat(s.stateTimesS().get(OrcaDrone.AVOIDING)).isPositive();
            assertThat(s.stateTimesS().get(OrcaDrone.NORMAL) + s.stateTimesS().get(OrcaDrone.AVOIDING))
                    .isCloseTo(30, org.assertj.core.api.Assertions.within(0.01));
            assertThat(s.measures().get("maxDeviationMps")).isGreaterThan(0.5);
        }
        System.out.println("min distance " + minDistance + ", drone 1 " + stats.get(1) + ", drone 2 " + stats.get(2));
    }

    private static void place(Swarm swarm, double[][] pos, double[][] vel) {
        for (int i = 0; i < 2; i++) {
            double speed = Math.hypot(vel[i][0], vel[i][1]);
            double heading = Math.toDegrees(Math.atan2(vel[i][0], vel[i][1]));
            FakeDrone d = swarm.drone(i + 1);
            int wp = d.state().currentWaypoint();
            d.placeAt(at(pos[i][0], pos[i][1], 20), speed, heading < 0 ? heading + 360 : heading, "AUTO");
            d.reportCurrentWaypoint(wp);
        }
    }

    private static GeoPoint at(double eastM, double northM, double altM) {
        return FakeDrone.offset(HOME, eastM, northM, altM);
    }
}
