package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Percentage.withPercentage;

import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionItem;
import io.dronefleet.mavlink.common.MissionItemReached;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Predicate;
import org.collisionsim.api.GeoPoint;
import org.junit.jupiter.api.Test;

/**
 * The navigator flying a mission on the real position controller and mission server (no firmware modes around
 * them): fast waypoints reached a leash ahead and corners cut as 3.5's AC_WPNav does, steep legs flown along the
 * 3-D line, hold times, DO_ items run on the way, MISSION_CURRENT and MISSION_ITEM_REACHED as SITL sends them.
 */
class NavigatorTest {

    private static final GeoPoint HOME = new GeoPoint(39.48, -0.35, 10);
    private static final long STEP_NANOS = 20_000_000L;

    private final Outbox outbox = new Outbox();
    private final CopterParameters params = new CopterParameters(1, outbox);
    private final LocalFrame frame = LocalFrame.around(HOME);
    private final LandDetector ground = new LandDetector();
    private final PositionController position = new PositionController(0, params, WindGusts.calm());
    private final MissionServer mission = new MissionServer(1, false, HOME, outbox, 255, 190);
    private final Navigator navigator = new Navigator(params, position, mission, ground, frame, outbox);
    private final List<Object> sent = new ArrayList<>();
    private long now;

    private MissionItem waypoint(int seq, double northM, double eastM, float holdS) {
        return waypoint(seq, northM, eastM, 20, holdS);
    }

    private MissionItem waypoint(int seq, double northM, double eastM, double altM, float holdS) {
        GeoPoint p = frame.toGeo(eastM, northM, altM);
        return CopterHarness.item(seq, MavCmd.MAV_CMD_NAV_WAYPOINT, p.latDeg(), p.lonDeg(), altM, holdS, 0);
    }

    private void upload(List<MissionItem> items) {
        mission.handle(MissionCount.builder().targetSystem(1).count(items.size()).build(), 0, null);
        for (MissionItem it : items) {
            mission.handle(it, 0, null);
        }
        outbox.drain();
    }

    /** Lifts off, climbs to the mission's 20 m as a take-off would, and starts the mission at item 1. */
    private void start() {
        ground.step(0, true, true, false, 0);
        position.climbHere(20);
        for (; Math.abs(position.upM() - 20) > 0.01 || Math.abs(position.velUpMps()) > 0.01; now += STEP_NANOS) {
            position.step(STEP_NANOS / 1e9, now, 0);
        }
        navigator.startMission(1, now);
        sent.addAll(outbox.drain());
    }

    /** Flies until the payload the condition picks is sent; returns the seconds it took. */
    private double flyUntil(Predicate<Object> sentPayload) {
        long from = now;
        for (; now < 300_000_000_000L; now += STEP_NANOS) {
            position.step(STEP_NANOS / 1e9, now, 0);
            navigator.progress(now);
            List<Object> out = outbox.drain();
            sent.addAll(out);
            if (out.stream().anyMatch(sentPayload)) {
                return (now - from) / 1e9;
            }
        }
        throw new AssertionError("never sent");
    }

    private static Predicate<Object> reached(int seq) {
        return m -> m instanceof MissionItemReached r && r.seq() == seq;
    }

    /** Starts the mission at item 1, in the air, and flies until item seq is reached; returns the speed then. */
    private double speedWhenReached(int seq) {
        start();
        flyUntil(reached(seq));
        return position.groundSpeedMps();
    }

    @Test
    void aWaypointWithTheNextLegStraightOnIsPassedAtFullSpeedAndDoItemsRunOnTheWay() {
        upload(List.of(waypoint(0, 0, 0, 0), waypoint(1, 400, 0, 0),
                CopterHarness.item(2, MavCmd.MAV_CMD_DO_CHANGE_SPEED, 0, 0, 0, 1, 10),
                waypoint(3, 800, 0, 0)));
        params.setMissionSpeed(10);
        assertThat(speedWhenReached(1)).isGreaterThan(9.5);
        assertThat(sent).filteredOn(MissionCurrent.class::isInstance).map(m -> ((MissionCurrent) m).seq())
                .as("the DO_ item is current only on the way to seq 3").containsExactly(1, 3);
    }

    @Test
    void aFastWaypointIsReachedWhenTheTargetGetsThereALeashAheadOfTheCopter() {
        upload(List.of(waypoint(0, 0, 0, 0), waypoint(1, 1000, 0, 0), waypoint(2, 1000, 1000, 0)));
        params.setMissionSpeed(10);
        assertThat(speedWhenReached(1)).isGreaterThan(9.5);
        // SITL 3.5.7 at 10 m/s: reached 48 m short, the leash being 50.5 m
        assertThat(1000 - position.northM()).isBetween(40.0, 51.0);
    }

    @Test
    void aShallowCornerIsCutAtSpeed() {
        // SITL 3.5.7 (6-crop-field): turns of 66–85° cut by 11–14 m at 6–8 m/s (76°: 13.8 m, 7.3 m/s); of 106°
        // and more flown through within 0.3 m (aSharpCornerIsFlownThrough)
        upload(List.of(waypoint(0, 0, 0, 0), waypoint(1, 1000, 0, 0), waypoint(2, 1259, 966, 0)));
        params.setMissionSpeed(10);
        double[] shallow = corner(1000, 0);
        assertThat(shallow[0]).as("corner cut").isBetween(11.0, 16.0);
        assertThat(shallow[1]).as("slowest").isBetween(6.0, 8.5);
    }

    @Test
    void aSharpCornerIsFlownThrough() {
        upload(List.of(waypoint(0, 0, 0, 0), waypoint(1, 1000, 0, 0), waypoint(2, 0, 600, 0)));
        params.setMissionSpeed(10);
        double[] sharp = corner(1000, 0);
        assertThat(sharp[0]).as("corner cut").isLessThan(1.0);
        assertThat(sharp[1]).as("slowest").isLessThan(1.0);
    }

    /** Flies from the start to waypoint 2; the closest approach to (north, east) and the slowest speed near it. */
    private double[] corner(double northM, double eastM) {
        start();
        double closest = Double.MAX_VALUE;
        double slowest = Double.MAX_VALUE;
        for (; navigator.lastReachedSeq() < 2; now += STEP_NANOS) {
            position.step(STEP_NANOS / 1e9, now, 0);
            navigator.progress(now);
            double d = Math.hypot(position.northM() - northM, position.eastM() - eastM);
            closest = Math.min(closest, d);
            if (d < 60) {
                slowest = Math.min(slowest, position.groundSpeedMps());
            }
        }
        outbox.drain();
        return new double[] {closest, slowest};
    }

    /** Flies on until the given time after {@code now}; the horizontal and the vertical speed then. */
    private double[] speedsAfter(double seconds) {
        for (long end = now + (long) (seconds * 1e9); now < end; now += STEP_NANOS) {
            position.step(STEP_NANOS / 1e9, now, 0);
            navigator.progress(now);
        }
        sent.addAll(outbox.drain());
        return new double[] {position.groundSpeedMps(), position.velUpMps()};
    }

    @Test
    void aSteepLegIsFlownAlongTheLineAtTheVerticalLimitWithTheHorizontalSpeedScaledDown() {
        // SITL 3.5.7 (docs/emulator-fidelity.md, "Orders in flight"), WPNAV_SPEED 5 m/s: 40 m up over 60 m, then
        // 40 m down over 60 m; on each line AC_WPNav's speed is its vertical limit stretched to the slope (4.5 and
        // 2.7 m/s along the line), the climb's lag behind the target taking a share of the leash
        upload(List.of(waypoint(0, 0, 0, 0), waypoint(1, 60, 0, 60, 0), waypoint(2, 120, 0, 20, 0),
                waypoint(3, 120, 200, 20, 0)));
        start();
        double[] climbing = speedsAfter(10);
        // SITL: a steady 3.22 m/s horizontally, 2.1 m/s up (the line's 40/60 slope)
        assertThat(climbing[0]).isCloseTo(3.22, withPercentage(10));
        assertThat(climbing[1]).isCloseTo(2.1, withPercentage(10));
        flyUntil(reached(1));
        // SITL: fast, so reached with the copter still 5.8 m short horizontally and 3.7 m below
        assertThat(60 - position.northM()).isBetween(4.0, 8.0);
        assertThat(60 - position.upM()).isBetween(1.5, 5.0);
        double[] descending = speedsAfter(15);
        // SITL: a steady 1.95 m/s horizontally, 1.30 m/s down, within WPNAV_SPEED_DN's 1.5
        assertThat(descending[0]).isCloseTo(1.95, withPercentage(10));
        assertThat(-descending[1]).isCloseTo(1.30, withPercentage(10));
        assertThat(position.upM() - (60 - 40 * (position.northM() - 60) / 60)).as("on the line").isBetween(-1.5, 1.5);
    }

    @Test
    void aHoldTimeStopsAtTheWaypointAndWaitsBeforeGoingOn() {
        upload(List.of(waypoint(0, 0, 0, 0), waypoint(1, 400, 0, 3), waypoint(2, 800, 0, 0)));
        params.setMissionSpeed(10);
        // within WPNAV_RADIUS of a waypoint it stops at, still slowing (SITL overshoots a go-to's end by 0.5 m)
        assertThat(speedWhenReached(1)).as("slowing to stop, not passing").isLessThan(4.5);
        double holdS = flyUntil(m -> m instanceof MissionCurrent c && c.seq() == 2);
        assertThat(holdS).isBetween(2.99, 3.03);
        assertThat(position.groundSpeedMps()).as("stopped by the end of the hold").isLessThan(0.3);
        assertThat(mission.currentSeq()).isEqualTo(2);
        flyUntil(reached(2));
        assertThat(navigator.lastReachedSeq()).isEqualTo(2);
        now += 20_000_000_000L;
        for (long t = now - 20_000_000_000L; t < now; t += STEP_NANOS) {
            position.step(STEP_NANOS / 1e9, t, 0);
            navigator.progress(t);
        }
        assertThat(position.groundSpeedMps()).as("end of mission: holds where it stops").isLessThan(0.3);
    }
}
