package org.collisionsim.avoidance;

import org.collisionsim.api.UtmPoint;
import org.junit.jupiter.api.Test;

import java.time.Duration;
import java.util.Map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

class CollisionCheckTest {

    private static UtmPoint at(double x, double y, double alt) {
        return new UtmPoint(725_000 + x, 4_373_000 + y, alt, 30, false);
    }

    private final CollisionCheck check = CollisionCheck.of(MediumConfig.defaults()); // 5 m, 20 m

    @Test
    void aPairIsACollisionOnlyIfCloseBothHorizontallyAndVertically() {
        var found = check.check(Map.of(
                1, at(0, 0, 20),
                2, at(3, 4, 30),      // 5 m horizontally: not under 5
                3, at(1, 2, 39.9),    // 2.2 m from 1, 19.9 m above: collision
                4, at(0, 1, 40.5)), 7L); // 1 m from 1 but 20.5 m above; 2.2 m... from 3, 0.6 m above
        assertThat(found).extracting(CollisionCheck.Collision::droneA, CollisionCheck.Collision::droneB)
                .containsExactly(org.assertj.core.groups.Tuple.tuple(1, 3), org.assertj.core.groups.Tuple.tuple(2, 3),
                        org.assertj.core.groups.Tuple.tuple(2, 4), org.assertj.core.groups.Tuple.tuple(3, 4));
        assertThat(found.get(0).horizontalM()).isCloseTo(Math.sqrt(5), within(1e-9));
        assertThat(found.get(0).verticalM()).isCloseTo(19.9, within(1e-9));
        assertThat(found.get(0).atNanos()).isEqualTo(7L);
    }

    @Test
    void aPairTenMetresApartVerticallyIsACollisionInsideTheThesisHalfHeightButNotInsideFiveMetres() {
        // drone 2 flies right over drone 1, 10 m above it, crossing it between the checks
        Map<Integer, UtmPoint> before = Map.of(1, at(0, 0, 20), 2, at(-6, 1, 30));
        Map<Integer, UtmPoint> after = Map.of(1, at(0, 0, 20), 2, at(6, 1, 30));
        CollisionCheck lowered = new CollisionCheck(5, 5);
        lowered.check(before, 0);
        assertThat(lowered.check(after, 1)).isEmpty();
        check.check(before, 0);
        assertThat(check.check(after, 1)).singleElement().satisfies(c -> {
            assertThat(c.horizontalM()).isCloseTo(1, within(1e-9));
            assertThat(c.verticalM()).isCloseTo(10, within(1e-9));
        });

        // how close the volumes came, either way: 1 m horizontally (within 20 m vertically; never within 5 m)...
        assertThat(check.minimumHorizontalSeparation()).hasValueSatisfying(s ->
                assertThat(s.distanceM()).isCloseTo(1, within(1e-9)));
        assertThat(lowered.minimumHorizontalSeparation()).isEmpty();
        // ...and 10 m vertically, within the 5 m radius for both
        assertThat(check.minimumVerticalSeparation()).hasValueSatisfying(s ->
                assertThat(s.distanceM()).isCloseTo(10, within(1e-9)));
        assertThat(lowered.minimumVerticalSeparation()).hasValueSatisfying(s ->
                assertThat(s.distanceM()).isCloseTo(10, within(1e-9)));
    }

    @Test
    void theHalfHeightAndTheRadiusComeFromTheEngineKeys() {
        CollisionCheck configured = CollisionCheck.of(new MediumConfig(Duration.ofMillis(500), 3, 2.5));
        var found = configured.check(Map.of(
                1, at(0, 0, 20), 2, at(2, 0, 22.4),
                3, at(100, 0, 20), 4, at(102, 0, 22.6),    // above the half-height
                5, at(200, 0, 20), 6, at(203.1, 0, 20)), 0); // beyond the radius
        assertThat(found).extracting(CollisionCheck.Collision::droneA).containsExactly(1);
    }

    @Test
    void aDroneDescendingOntoAnotherBetweenTwoChecksCollidesThroughTheTopOfItsCylinder() {
        // At the first check drone 2 is right above drone 1 but 35 m higher; at the next it is level, 8 m off. The
        // closest horizontal approach (0 m, 35 m above) is no collision: it is within the 20 m half-height from
        // t = 3/7 on, then already 3.4 m off horizontally.
        check.check(Map.of(1, at(0, 0, 10), 2, at(0, 0, 45)), 0);
        assertThat(check.check(Map.of(1, at(0, 0, 10), 2, at(8, 0, 10)), 1)).singleElement().satisfies(c -> {
            assertThat(c.horizontalM()).isCloseTo(8 * 3 / 7.0, within(1e-9));
            assertThat(c.verticalM()).isCloseTo(20, within(1e-9));
        });
        assertThat(check.minimumVerticalSeparation()).hasValueSatisfying(s ->
                assertThat(s.distanceM()).isCloseTo(35 - 35 * 5 / 8.0, within(1e-9))); // where it leaves the radius
    }

    @Test
    void pairsThatNeverComeWithinTheVolumeLeaveItsSeparationsUnset() {
        // 8 m abeam at one altitude: within the half-height, never within the radius
        check.check(Map.of(1, at(0, 0, 10), 2, at(-10, 8, 10)), 0);
        check.check(Map.of(1, at(0, 0, 10), 2, at(10, 8, 10)), 1);
        assertThat(check.minimumHorizontalSeparation()).hasValueSatisfying(s ->
                assertThat(s.distanceM()).isCloseTo(8, within(1e-9)));
        assertThat(check.minimumVerticalSeparation()).isEmpty();
    }

    @Test
    void farApartIsNoCollision() {
        assertThat(check.check(Map.of(1, at(0, 0, 20), 2, at(100, 0, 20)), 0)).isEmpty();
        assertThat(check.check(Map.of(1, at(0, 0, 20)), 0)).isEmpty();
    }

    @Test
    void tracksTheMinimumSeparationOverall() {
        check.check(Map.of(1, at(0, 0, 20), 2, at(100, 0, 20), 3, at(0, 300, 20)), 1);
        assertThat(check.minimumSeparation()).contains(new CollisionCheck.Separation(1, 2, 100, 1));
        check.check(Map.of(1, at(0, 0, 20), 2, at(30, 0, 20), 3, at(0, 300, 20)), 2);
        check.check(Map.of(1, at(0, 0, 20), 2, at(60, 0, 24)), 3);

        assertThat(check.minimumSeparation()).contains(new CollisionCheck.Separation(1, 2, 30, 2));
    }

    @Test
    void aPairCloseInAltitudeOnlyStillSetsTheMinimumIn3d() {
        // 2 and 3 pass 1 m apart horizontally but 40 m apart vertically: 40.01 m in 3D, more than 1 and 2's 30 m
        check.check(Map.of(1, at(0, 0, 20), 2, at(30, 0, 20), 3, at(31, 0, 60)), 1);
        assertThat(check.minimumSeparation()).contains(new CollisionCheck.Separation(1, 2, 30, 1));
        check.check(Map.of(1, at(0, 0, 20), 2, at(100, 0, 20), 3, at(101, 0, 30)), 2);
        assertThat(check.minimumSeparation()).hasValueSatisfying(s -> {
            assertThat(s.droneA()).isEqualTo(2);
            assertThat(s.distanceM()).isCloseTo(Math.sqrt(1 + 100), within(1e-9));
        });
    }

    @Test
    void noSeparationBeforeTwoDronesWereSeen() {
        assertThat(check.minimumSeparation()).isEmpty();
    }

    @Test
    void dronesThatPassThroughEachOtherBetweenTwoChecksCollide() {
        // Head-on at 12 m/s each, checked once a second: 12 m apart at both checks, 0 m half way.
        assertThat(check.check(Map.of(1, at(0, 0, 10), 2, at(12, 0, 10)), 0)).isEmpty();
        var found = check.check(Map.of(1, at(12, 0, 10), 2, at(0, 0, 10)), 1);
        assertThat(found).singleElement().satisfies(c -> assertThat(c.horizontalM()).isCloseTo(0, within(1e-9)));
        assertThat(check.minimumSeparation()).hasValueSatisfying(s ->
                assertThat(s.distanceM()).isCloseTo(0, within(1e-9)));
    }

    @Test
    void closestApproachBetweenChecksSetsTheMinimumSeparation() {
        // Drone 2 flies past drone 1 at 8 m abeam: 20 m away at both checks, 8 m at its closest.
        check.check(Map.of(1, at(0, 0, 10), 2, at(-18.33, 8, 10)), 0);
        assertThat(check.check(Map.of(1, at(0, 0, 10), 2, at(18.33, 8, 10)), 1)).isEmpty();
        assertThat(check.minimumSeparation()).hasValueSatisfying(s ->
                assertThat(s.distanceM()).isCloseTo(8, within(1e-9)));
    }
}
