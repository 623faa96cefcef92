package org.collisionsim.protocol.thesis;

import static org.assertj.core.api.Assertions.assertThat;
import static org.collisionsim.protocol.thesis.Fixtures.at;
import static org.collisionsim.protocol.thesis.Fixtures.beacon;
import static org.collisionsim.protocol.thesis.Fixtures.flying;
import static org.collisionsim.protocol.thesis.Fixtures.holding;
import static org.collisionsim.protocol.thesis.Fixtures.line;
import static org.collisionsim.protocol.thesis.Fixtures.utm;

import org.collisionsim.api.UtmPoint;
import org.junit.jupiter.api.Test;

class RiskCheckTest {

    private static final long NOW = 50_000_000_000L;
    private final RiskCheck check = new RiskCheck(ProtocolConfig.defaults());
    private final UtmPoint me = utm(0, 0);
    private final TimedBeacon eastbound = at(flying(1, me, 10, 0), NOW);

    @Test
    void headOnDronesMeetingSoonAreARisk() {
        TimedBeacon westbound = at(flying(2, utm(100, 0), -10, 0), NOW);
        assertThat(check.hasRisk(eastbound, westbound, me)).isTrue();
    }

    @Test
    void pathsCrossingAtDifferentTimesAreNoRisk() {
        // It crosses my line at east 50 (where I am at 5 s) after 10 s: the places match, the times do not.
        TimedBeacon northbound = at(flying(2, utm(50, -100), 0, 10), NOW);
        assertThat(check.hasRisk(eastbound, northbound, me)).isFalse();
        // The same crossing 5 s later is a risk.
        TimedBeacon onTime = at(flying(2, utm(50, -50), 0, 10), NOW);
        assertThat(check.hasRisk(eastbound, onTime, me)).isTrue();
    }

    @Test
    void timesComeFromTheFixNotTheSend() {
        // Fixed now, a drone at east 200 heading west meets me at east 100: beyond 90 m, no action yet.
        TimedBeacon fresh = at(flying(2, utm(200, 0), -10, 0), NOW);
        assertThat(check.hasRisk(eastbound, fresh, me)).isFalse();
        // The same points fixed 5 s before sending: it is 50 m further on now, we meet at east 75.
        TimedBeacon aged = at(beacon(2, ProtocolState.NORMAL, -1, 10, 5_000_000_000L,
                line(utm(200, 0), -10, 0, 50)), NOW);
        assertThat(check.hasRisk(eastbound, aged, me)).isTrue();
    }

    @Test
    void altitudeDifferenceExcludesTheRisk() {
        TimedBeacon above = at(flying(2, utm(100, 0, 20 + 55), -10, 0), NOW);
        assertThat(check.hasRisk(eastbound, above, me)).isFalse();
        TimedBeacon slightlyAbove = at(flying(2, utm(100, 0, 20 + 45), -10, 0), NOW);
        assertThat(check.hasRisk(eastbound, slightlyAbove, me)).isTrue();
    }

    @Test
    void riskFartherThanTheMaximumDistanceIsNotActedOn() {
        // Meeting at east 100 after 10 s: 100 m from me, over the 90 m limit.
        TimedBeacon westbound = at(flying(2, utm(200, 0), -10, 0), NOW);
        assertThat(check.hasRisk(eastbound, westbound, me)).isFalse();
        TimedBeacon closer = at(flying(2, utm(170, 0), -10, 0), NOW);
        assertThat(check.hasRisk(eastbound, closer, me)).isTrue();
    }

    @Test
    void parallelPathsFartherThanTheRiskDistanceAreNoRisk() {
        TimedBeacon alongside = at(flying(2, utm(0, 21), 10, 0), NOW);
        assertThat(check.hasRisk(eastbound, alongside, me)).isFalse();
        TimedBeacon near = at(flying(2, utm(0, 19), 10, 0), NOW);
        assertThat(check.hasRisk(eastbound, near, me)).isTrue();
    }

    @Test
    void aHoveringDroneOnMyPathIsARiskWhateverTheTime() {
        TimedBeacon hovering = at(holding(2, ProtocolState.NORMAL, -1, utm(80, 3)), NOW - 3_000_000_000L);
        assertThat(check.hasRisk(eastbound, hovering, me)).isTrue();
        TimedBeacon standingStill = at(holding(2, ProtocolState.STAND_STILL, 1, utm(80, 3), utm(-300, 3)), NOW);
        assertThat(check.hasRisk(eastbound, standingStill, me))
                .as("only its position counts, not the waypoints behind me").isTrue();
        TimedBeacon offPath = at(holding(2, ProtocolState.STAND_STILL, 1, utm(80, 30), utm(-300, 0)), NOW);
        assertThat(check.hasRisk(eastbound, offPath, me)).isFalse();
    }

    @Test
    void whenIHoverAnyPointOfTheOtherNearMeIsARisk() {
        TimedBeacon mine = at(holding(1, ProtocolState.NORMAL, -1, me), NOW);
        TimedBeacon incoming = at(flying(2, utm(200, 5), -10, 0), NOW);
        assertThat(check.hasRisk(mine, incoming, me)).isTrue();
        TimedBeacon leaving = at(flying(2, utm(30, 0), 10, 0), NOW);
        assertThat(check.hasRisk(mine, leaving, me)).isFalse();
    }

    @Test
    void aDroneHoldingStillInTheProtocolIsARiskOnlyWithinTheSafeDistanceOfMyPath() {
        // 10 m off my line: inside the risk distance (20 m), outside the safe distance (7.5 m)
        TimedBeacon yieldingOff = at(holding(2, ProtocolState.GO_ON_PLEASE, 3, utm(42, 10)), NOW);
        assertThat(check.hasRisk(eastbound, yieldingOff, me)).isFalse();
        TimedBeacon yieldingOn = at(holding(2, ProtocolState.GO_ON_PLEASE, 3, utm(42, 6)), NOW);
        assertThat(check.hasRisk(eastbound, yieldingOn, me)).isTrue();
        // Between two of my points (40 and 45 east): the segment counts, not only the points.
        TimedBeacon standingOn = at(holding(2, ProtocolState.STAND_STILL, 3, utm(42.5, 7), utm(42.5, 300)), NOW);
        assertThat(check.hasRisk(eastbound, standingOn, me)).isTrue();
    }

    @Test
    void aDroneStillBrakingOrSlowInNormalFlightKeepsTheRiskDistance() {
        TimedBeacon braking = at(beacon(2, ProtocolState.STAND_STILL, 3, 2.0, 0,
                java.util.List.of(Fixtures.point(utm(42, 10)))), NOW);
        assertThat(check.hasRisk(eastbound, braking, me)).as("not stopped yet").isTrue();
        TimedBeacon slowNormal = at(holding(2, ProtocolState.NORMAL, -1, utm(42, 10)), NOW);
        assertThat(check.hasRisk(eastbound, slowNormal, me)).as("normal flight: it may move off").isTrue();
    }

    @Test
    void aMoveAsideIsBlockedNearAHoveringDroneOrNearAnyPredictedPoint() {
        UtmPoint safe = utm(0, -8);
        TimedBeacon hoveringBeyond = at(holding(2, ProtocolState.GO_ON_PLEASE, 3, utm(0, -14)), NOW);
        assertThat(check.blocksMove(me, safe, hoveringBeyond)).as("6 m from the safe point").isTrue();
        TimedBeacon hoveringAside = at(holding(2, ProtocolState.GO_ON_PLEASE, 3, utm(12, -4)), NOW);
        assertThat(check.blocksMove(me, safe, hoveringAside)).as("12 m from the way").isFalse();
        // Whatever the time: it crosses the way 20 s from now.
        TimedBeacon crossingLater = at(flying(2, utm(-200, -4), 10, 0), NOW);
        assertThat(check.blocksMove(me, safe, crossingLater)).isTrue();
        TimedBeacon farAway = at(flying(2, utm(-200, -60), 10, 0), NOW);
        assertThat(check.blocksMove(me, safe, farAway)).isFalse();
    }
}
