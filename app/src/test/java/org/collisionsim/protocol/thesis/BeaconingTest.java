package org.collisionsim.protocol.thesis;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.testkit.FakeDrone;
import org.collisionsim.testkit.FakeRadio;
import org.collisionsim.testkit.ManualClock;
import org.junit.jupiter.api.Test;

/** When beacons go on the air: on the period's instants, or a seeded random fraction of the jitter later. */
class BeaconingTest {

    private static final long PERIOD_NANOS = 200_000_000;

    /**
     * The instants drone 1 sends its first {@code beacons} beacons (the first period starts at once), its random
     * numbers seeded with {@code seed}.
     */
    private static List<Long> sendTimes(Duration jitter, long seed, int beacons) {
        ManualClock clock = new ManualClock();
        List<Long> at = new ArrayList<>();
        FakeDrone drone = new FakeDrone(1, clock, new GeoPoint(39.48, -0.34, 0), new FakeRadio((to, b) ->
                at.add(clock.nowNanos())));
        drone.seedRandom(seed);
        BeaconPlanner planner = new BeaconPlanner(1, ProtocolConfig.defaults(), new BeaconPlannerTest.FakeSource());
        try (Beaconing b = Beaconing.start(planner, drone, Duration.ofNanos(PERIOD_NANOS), jitter)) {
            clock.advance(Duration.ofNanos(PERIOD_NANOS * (beacons - 1) + jitter.toNanos()));
            assertThat(b.sent()).isEqualTo(at.size());
        }
        return at;
    }

    @Test
    void withoutJitterEveryBeaconLeavesOnItsPeriodsInstant() {
        assertThat(sendTimes(Duration.ZERO, 1, 4)).containsExactly(0L, 200_000_000L, 400_000_000L,
                600_000_000L);
    }

    @Test
    void withJitterEachBeaconLeavesUpToTheJitterLaterSeededByTheDrone() {
        Duration jitter = Duration.ofMillis(20);
        List<Long> at = sendTimes(jitter, 1, 200);
        assertThat(at).hasSize(200);
        List<Long> late = new ArrayList<>();
        for (int i = 0; i < at.size(); i++) {
            late.add(at.get(i) - i * PERIOD_NANOS);
        }
        assertThat(late).allMatch(d -> d >= 0 && d <= jitter.toNanos());
        // spread over the whole jitter, not bunched: both halves hold a good share of the 200
        assertThat(late.stream().filter(d -> d < jitter.toNanos() / 2).count()).isBetween(70L, 130L);
        assertThat(sendTimes(jitter, 1, 200)).as("the same seed, the same instants").isEqualTo(at);
        assertThat(sendTimes(jitter, 2, 200)).as("another drone's seed, other instants").isNotEqualTo(at);
    }

    @Test
    void aJitteredBeaconStillPendingWhenBeaconingStopsIsNotSent() {
        ManualClock clock = new ManualClock();
        List<Long> at = new ArrayList<>();
        FakeDrone drone = new FakeDrone(1, clock, new GeoPoint(39.48, -0.34, 0), new FakeRadio((to, b) ->
                at.add(clock.nowNanos())));
        Beaconing b = Beaconing.start(new BeaconPlanner(1, ProtocolConfig.defaults(),
                new BeaconPlannerTest.FakeSource()), drone, Duration.ofNanos(PERIOD_NANOS), Duration.ofMillis(150));
        clock.advance(Duration.ofNanos(PERIOD_NANOS)); // the second period fired; its beacon waits up to 150 ms
        b.close();
        clock.advance(Duration.ofSeconds(1));
        assertThat(at).as("nothing on the air after the close").allMatch(t -> t <= PERIOD_NANOS);
        assertThat(b.sent()).isEqualTo(at.size());
    }
}
