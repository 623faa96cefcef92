package org.collisionsim.protocol.thesis;

import org.collisionsim.api.UtmPoint;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

class BeaconPlannerTest {

    private static final double X0 = 725_000;
    private static final double Y0 = 4_373_000;

    static UtmPoint at(double x, double y, double alt) {
        return new UtmPoint(X0 + x, Y0 + y, alt, 30, false);
    }

    private static Beacon.BeaconPoint wire(double x, double y, double alt) {
        return new Beacon.BeaconPoint((float) (X0 + x), (float) (Y0 + y), (float) alt);
    }

    /** A source whose values the test changes between beacons. */
    static final class FakeSource implements BeaconSource {
        OwnFix fix = new OwnFix(0, at(0, 0, 20), 10);
        ProtocolState state = ProtocolState.NORMAL;
        int avoiding = -1;
        int events;
        List<UtmPoint> remaining = List.of(at(1000, 0, 20));
        Optional<UtmPoint> safe = Optional.empty();

        public OwnFix fix() { return fix; }
        public Status status() { return new Status(state, avoiding); }
        public int eventCount() { return events; }
        public List<UtmPoint> remainingWaypoints() { return remaining; }
        public Optional<UtmPoint> safePoint() { return safe; }
    }

    private final FakeSource source = new FakeSource();
    private final BeaconPlanner planner = new BeaconPlanner(4, ProtocolConfig.defaults(), source);

    private List<Beacon.BeaconPoint> plan(ProtocolState state, double speedMps) {
        return planner.points(new OwnFix(0, at(0, 0, 20), speedMps), state, source.remaining, source.safe);
    }

    @Test
    void normalFlightPredictsOnePointPerHopOverTheHorizon() {
        List<Beacon.BeaconPoint> points = plan(ProtocolState.NORMAL, 10);
        assertThat(points).hasSize(50); // 25 s / 0.5 s
        for (int k = 0; k < 50; k++) {
            assertThat(points.get(k)).isEqualTo(wire(5 * k, 0, 20)); // 10 m/s · 0.5 s
        }
    }

    @Test
    void predictionTurnsAtWaypointsAndStaysAtTheLastForTheRestOfTheHorizon() {
        source.remaining = List.of(at(12, 0, 20), at(12, 10, 30));
        List<Beacon.BeaconPoint> points = plan(ProtocolState.NORMAL, 10);
        // 5 m steps: 5, 10 on the first leg; 3 m left over and 2 m on the second leg; then the last waypoint, where
        // the drone lands: it is there until the end of the horizon (25 s, 50 points).
        assertThat(points.subList(0, 6)).containsExactly(wire(0, 0, 20), wire(5, 0, 20), wire(10, 0, 20),
                wire(12, 3, 23), wire(12, 8, 28), wire(12, 10, 30));
        assertThat(points).hasSize(50);
        assertThat(points.subList(6, 50)).containsOnly(wire(12, 10, 30));
    }

    @Test
    void maxPointsCapsThePrediction() {
        ProtocolConfig c = ProtocolConfig.defaults();
        ProtocolConfig few = new ProtocolConfig(c.beaconPeriod(), c.beaconJitter(), c.beaconsPerRenewal(),
                c.beaconExpiration(), c.beaconHorizon(), c.hop(), c.minSpeedToPredictMps(), 7,
                c.collisionCheckPeriod(), c.collisionDistanceM(), c.collisionAltitudeM(), c.riskDistanceM(),
                c.riskAltitudeM(), c.riskTime(), c.maxDistanceToRiskM(), c.riskCheckPeriod(), c.safeDistanceM(),
                c.standStillWait(), c.overtakeCheck(), c.relistenAfterSolving(), c.deadlockTimeout());
        BeaconPlanner p = new BeaconPlanner(4, few, source);
        assertThat(p.points(new OwnFix(0, at(0, 0, 20), 10), ProtocolState.PASSING_BY, source.remaining,
                Optional.empty())).hasSize(7).last().isEqualTo(wire(30, 0, 20));
    }

    @Test
    void slowOrGivingWayMeansTheCurrentPositionOnly() {
        assertThat(plan(ProtocolState.NORMAL, 0.9)).containsExactly(wire(0, 0, 20));
        assertThat(plan(ProtocolState.PASSING_BY, 0.5)).containsExactly(wire(0, 0, 20));
        assertThat(plan(ProtocolState.GO_ON_PLEASE, 10)).containsExactly(wire(0, 0, 20));
    }

    @Test
    void standingStillSendsTheRemainingWaypoints() {
        source.remaining = List.of(at(100, 0, 20), at(100, 200, 25), at(0, 300, 20));
        assertThat(plan(ProtocolState.STAND_STILL, 0)).containsExactly(wire(0, 0, 20), wire(100, 0, 20),
                wire(100, 200, 25), wire(0, 300, 20));
    }

    @Test
    void movingAsideSendsTheWayToTheSafePoint() {
        source.safe = Optional.of(at(0, 7.5, 20));
        // Starting to move (below the minimum speed), the points are spaced at the minimum speed: 0.5 m.
        List<Beacon.BeaconPoint> slow = plan(ProtocolState.MOVING_ASIDE, 0);
        assertThat(slow).hasSize(16).startsWith(wire(0, 0, 20), wire(0, 0.5, 20)).endsWith(wire(0, 7.5, 20));
        assertThat(plan(ProtocolState.MOVING_ASIDE, 4)).containsExactly(wire(0, 0, 20), wire(0, 2, 20),
                wire(0, 4, 20), wire(0, 6, 20), wire(0, 7.5, 20));
        source.safe = Optional.empty();
        assertThat(plan(ProtocolState.MOVING_ASIDE, 4)).containsExactly(wire(0, 0, 20));
    }

    @Test
    void pointsAreRenewedEveryNBeaconsAndOnlyAgeChangesInBetween() {
        List<Beacon> sent = new ArrayList<>();
        for (int i = 0; i < 11; i++) {
            long now = i * 200_000_000L;
            source.fix = new OwnFix(now - 30_000_000L, at(2 * i, 0, 20), 10 + i);
            source.state = i / 5 == 1 ? ProtocolState.STAND_STILL : ProtocolState.NORMAL;
            source.avoiding = i / 5 == 1 ? 7 : -1;
            source.events = i;
            sent.add(planner.next(now));
        }
        for (int i = 0; i < sent.size(); i++) {
            Beacon b = sent.get(i);
            int renewedAt = i / 5 * 5;
            assertThat(b.droneId()).isEqualTo((short) 4);
            assertThat(b.sequence()).isEqualTo(i);
            assertThat(b.state()).isEqualTo(i / 5 == 1 ? ProtocolState.STAND_STILL : ProtocolState.NORMAL);
            assertThat(b.avoidingId()).isEqualTo((short) (i / 5 == 1 ? 7 : -1));
            assertThat(b.eventCount()).as("beacon %d", i).isEqualTo((short) renewedAt);
            assertThat(b.speedMps()).isEqualTo(10f + renewedAt);
            assertThat(b.points().get(0)).isEqualTo(wire(2 * renewedAt, 0, 20));
            assertThat(b.ageNanos()).isEqualTo((i - renewedAt) * 200_000_000L + 30_000_000L);
            if (i % 5 != 0) {
                assertThat(b.points()).isSameAs(sent.get(renewedAt).points());
            }
        }
        // Each renewal plans for the state of its time: beacon 5 stood still, beacon 10 flew on at 20 m/s.
        assertThat(sent.get(5).points()).containsExactly(wire(10, 0, 20), wire(1000, 0, 20));
        assertThat(sent.get(10).points().get(1).x()).isCloseTo((float) (X0 + 20 + 10), within(0.1f));
    }

    @Test
    void aChangeOfStateOrAvoidedDroneRenewsThePointsAtOnce() {
        planner.next(0);
        source.fix = new OwnFix(190_000_000L, at(2, 0, 20), 0.2);
        source.state = ProtocolState.STAND_STILL;
        source.avoiding = 3;
        Beacon stopped = planner.next(200_000_000L);
        assertThat(stopped.state()).isEqualTo(ProtocolState.STAND_STILL);
        assertThat(stopped.points()).as("its position, then the waypoints: no stale predictions")
                .containsExactly(wire(2, 0, 20), wire(1000, 0, 20));
        assertThat(stopped.ageNanos()).isEqualTo(10_000_000L);
        source.avoiding = 5;
        source.fix = new OwnFix(390_000_000L, at(3, 0, 20), 0.1);
        assertThat(planner.next(400_000_000L).points().get(0)).as("another drone avoided").isEqualTo(wire(3, 0, 20));
        source.fix = new OwnFix(590_000_000L, at(4, 0, 20), 0.1);
        assertThat(planner.next(600_000_000L).points().get(0)).as("no change: the points stay")
                .isEqualTo(wire(3, 0, 20));
    }
}
