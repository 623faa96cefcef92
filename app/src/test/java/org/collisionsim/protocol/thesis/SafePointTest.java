package org.collisionsim.protocol.thesis;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.collisionsim.protocol.thesis.Fixtures.E0;
import static org.collisionsim.protocol.thesis.Fixtures.N0;
import static org.collisionsim.protocol.thesis.Fixtures.utm;

import java.util.List;
import java.util.Optional;
import org.collisionsim.api.UtmPoint;
import org.junit.jupiter.api.Test;

class SafePointTest {

    private static final double SAFE_M = 7.5;
    private static final double TARGET_M = SAFE_M + SafePoint.MARGIN_M;
    private final SafePoint finder = new SafePoint(SAFE_M);

    @Test
    void routeAlongAMeridianPushesMeEastOrWest() {
        List<UtmPoint> northSouth = List.of(utm(0, 100), utm(0, -100));
        UtmPoint p = finder.find(utm(3, 20), northSouth).orElseThrow();
        assertThat(p.eastingM() - E0).isCloseTo(TARGET_M, within(1e-9));
        assertThat(p.northingM() - N0).isCloseTo(20, within(1e-9));
        UtmPoint w = finder.find(utm(-1, -40), northSouth).orElseThrow();
        assertThat(w.eastingM() - E0).isCloseTo(-TARGET_M, within(1e-9));
    }

    @Test
    void routeAlongAParallelPushesMeNorthOrSouth() {
        List<UtmPoint> eastWest = List.of(utm(-100, 0), utm(100, 0));
        UtmPoint p = finder.find(utm(10, -2), eastWest).orElseThrow();
        assertThat(p.eastingM() - E0).isCloseTo(10, within(1e-9));
        assertThat(p.northingM() - N0).isCloseTo(-TARGET_M, within(1e-9));
    }

    @Test
    void exactlyOnTheLineGoesToTheLeftOfTheRoute() {
        // Heading east, left is north; heading west, left is south.
        UtmPoint east = finder.find(utm(10, 0), List.of(utm(-100, 0), utm(100, 0))).orElseThrow();
        assertThat(east.northingM() - N0).isCloseTo(TARGET_M, within(1e-9));
        UtmPoint west = finder.find(utm(10, 0), List.of(utm(100, 0), utm(-100, 0))).orElseThrow();
        assertThat(west.northingM() - N0).isCloseTo(-TARGET_M, within(1e-9));
    }

    @Test
    void diagonalRouteMovesAlongThePerpendicular() {
        List<UtmPoint> diagonal = List.of(utm(0, 0), utm(100, 100));
        UtmPoint me = utm(52, 48);
        UtmPoint p = finder.find(me, diagonal).orElseThrow();
        // Foot of the perpendicular is (50, 50); I am on the south-east side and stay there.
        double ex = p.eastingM() - E0 - 50;
        double ny = p.northingM() - N0 - 50;
        assertThat(Math.hypot(ex, ny)).isCloseTo(TARGET_M, within(1e-9));
        assertThat(ex).isCloseTo(-ny, within(1e-9));
        assertThat(ex).isPositive();
        assertThat(p.altM()).isEqualTo(me.altM());
    }

    @Test
    void aDroneClearOfTheRouteStaysWhereItIs() {
        List<UtmPoint> eastWest = List.of(utm(-100, 0), utm(100, 0));
        UtmPoint me = utm(0, 30);
        assertThat(finder.isOnRoute(me, eastWest)).isFalse();
        assertThat(finder.find(me, eastWest)).contains(me);
        // Beyond the end of the segment (s > 1) and far from its end: clear, though on the line's extension.
        UtmPoint ahead = utm(130, 0);
        assertThat(finder.isOnRoute(ahead, eastWest)).isFalse();
    }

    @Test
    void everySegmentIsClearedNotOnlyTheFirst() {
        // An L turn: moving off the east-west leg puts me near the north-south leg; both must end up clear.
        List<UtmPoint> turn = List.of(utm(-100, 0), utm(0, 0), utm(0, 100));
        UtmPoint me = utm(-5, 3);
        assertThat(finder.isOnRoute(me, turn)).isTrue();
        UtmPoint p = finder.find(me, turn).orElseThrow();
        assertThat(finder.isOnRoute(p, turn)).isFalse();
        assertThat(p.horizontalDistanceM(me)).isLessThan(20);
    }

    @Test
    void theOuterSideOfATurnIsKeptClearOfTheWaypoint() {
        List<UtmPoint> turn = List.of(utm(-100, 0), utm(0, 0), utm(0, 100));
        UtmPoint me = utm(3, -3);
        assertThat(finder.isOnRoute(me, turn)).isTrue();
        UtmPoint p = finder.find(me, turn).orElseThrow();
        assertThat(p.horizontalDistanceM(utm(0, 0))).isCloseTo(TARGET_M, within(1e-9));
    }

    @Test
    void noPointClearsANarrowCorridor() {
        // Out along one line and back along another 10 m away: no place is 7.5 m from both.
        List<UtmPoint> corridor = List.of(utm(-100, 0), utm(100, 0), utm(100, 10), utm(-100, 10));
        Optional<UtmPoint> p = finder.find(utm(0, 5), corridor);
        assertThat(p).isEmpty();
    }

    @Test
    void aSinglePointRouteHasNoSegment() {
        assertThat(finder.isOnRoute(utm(0, 0), List.of(utm(0, 0)))).isFalse();
    }

    @Test
    void onTwoRoutesAtOnceThePointIsClearOfBoth() {
        // A north-south route through me and an east-west one 2 m north of me: clear of both, not of one only.
        List<UtmPoint> northSouth = List.of(utm(0, 100), utm(0, -100));
        List<UtmPoint> eastWest = List.of(utm(-100, 4), utm(100, 4));
        UtmPoint p = finder.findClearOfAll(utm(1, 2), List.of(northSouth, eastWest)).orElseThrow();
        assertThat(finder.isOnRoute(p, northSouth)).isFalse();
        assertThat(finder.isOnRoute(p, eastWest)).isFalse();
        assertThat(finder.isOnAnyRoute(p, List.of(northSouth, eastWest))).isFalse();
        assertThat(finder.isOnAnyRoute(utm(1, 2), List.of(northSouth, eastWest))).isTrue();
    }
}
