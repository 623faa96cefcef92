package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.assertj.core.data.Percentage.withPercentage;
import static org.collisionsim.vehicle.emulator.CopterHarness.of;

import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavFrame;
import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionItem;
import io.dronefleet.mavlink.common.MissionItemReached;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionSetCurrent;
import io.dronefleet.mavlink.common.SetPositionTargetGlobalInt;
import io.dronefleet.mavlink.common.VfrHud;
import io.dronefleet.mavlink.util.EnumValue;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Predicate;
import java.util.function.ToDoubleFunction;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mavlink.CopterMode;
import org.junit.jupiter.api.Test;

/**
 * Orders a controller gives in flight, against ArduCopter 3.5.7 SITL (speed-up 5, its own clock): guided
 * velocities, a guided go-to by SET_POSITION_TARGET_GLOBAL_INT, the sign of GLOBAL_POSITION_INT.vz, a mission
 * uploaded again in AUTO, MISSION_SET_CURRENT, and AUTO resumed after GUIDED. The figures come from
 * docs/orders-notes.md, from its raw log ("T1–T3b": take off to 20 m, AUTO north along 300 m legs at WPNAV_SPEED
 * 5 m/s, sampled at 1 Hz) and from a second run sampled at 5 Hz (docs/emulator-fidelity.md, "Orders in flight");
 * each bound says which. Times are seconds after the (first) order. The orders go out as SITL's scripts sent
 * them: on their 0.2 s sampling, so their "2 Hz" is every 0.6 s and their "1 Hz" every 1.0–1.2 s.
 */
class EmulatedCopterOrdersTest {

    private static final double SAMPLE_S = 0.2;
    private static final double EPS = 1e-6;

    /** The copter as it would report itself, {@code s} seconds after an order. */
    record Sample(double s, double northM, double eastM, double altM, double velNorthMps, double velEastMps,
                  double climbMps) {

        double groundSpeedMps() {
            return Math.hypot(velNorthMps, velEastMps);
        }
    }

    /** Flies on for the given time, sampling every 0.2 s. */
    private static List<Sample> fly(CopterHarness h, double seconds) {
        return orders(h, new double[0], seconds, () -> { });
    }

    /**
     * Gives an order at each of the given times (multiples of 0.2 s from now, sampled first when they fall on a
     * sample, as SITL's scripts did) and flies on to {@code untilS}, sampling every 0.2 s.
     */
    private static List<Sample> orders(CopterHarness h, double[] atS, double untilS, Runnable order) {
        List<Sample> samples = new ArrayList<>();
        for (int k = 0; k * SAMPLE_S <= untilS + EPS; k++) {
            double t = k * SAMPLE_S;
            if (k > 0) {
                h.advanceSeconds(SAMPLE_S);
                samples.add(new Sample(t, h.northM(), h.eastM(), h.state().relativeAltM(),
                        h.state().velocityNorthMps(), h.state().velocityEastMps(), h.climbMps()));
            }
            for (double a : atS) {
                if (Math.abs(a - t) < EPS) {
                    order.run();
                }
            }
        }
        return samples;
    }

    /** {@code count} times, {@code periodS} apart from 0. */
    private static double[] every(double periodS, int count) {
        double[] times = new double[count];
        for (int i = 0; i < count; i++) {
            times[i] = i * periodS;
        }
        return times;
    }

    private static Sample first(List<Sample> samples, Predicate<Sample> passes) {
        return samples.stream().filter(passes).findFirst().orElseThrow();
    }

    private static Sample at(List<Sample> samples, double s) {
        return first(samples, x -> Math.abs(x.s() - s) < EPS);
    }

    private static double max(List<Sample> samples, ToDoubleFunction<Sample> quantity) {
        return samples.stream().mapToDouble(quantity).max().orElseThrow();
    }

    private static List<Sample> between(List<Sample> samples, double fromS, double toS) {
        return samples.stream().filter(x -> x.s() >= fromS - EPS && x.s() <= toS + EPS).toList();
    }

    /** Whether an answer acknowledges anything (SITL acknowledges no SET_POSITION_TARGET_* nor MISSION_SET_CURRENT). */
    private static boolean acknowledges(List<Object> answer) {
        return !of(answer, CommandAck.class).isEmpty() || !of(answer, MissionAck.class).isEmpty();
    }

    /** Took off in GUIDED to 20 m and hovers there (SITL: the order 4 s after reaching 19.5 m). */
    private static CopterHarness hoveringAt20m() {
        CopterHarness h = new CopterHarness();
        h.readyAndTakeOff(20);
        h.advanceUntil(() -> h.state().relativeAltM() >= 19.95, 30);
        h.advanceSeconds(4);
        return h;
    }

    /** The mission of the raw log: home, then 300 m north, 300 m east, 300 m south, all at {@code altM}. */
    private static List<MissionItem> square(CopterHarness h, double altM) {
        return List.of(CopterHarness.waypoint(0, CopterHarness.HOME), CopterHarness.waypoint(1, h.at(300, 0, altM)),
                CopterHarness.waypoint(2, h.at(300, 300, altM)), CopterHarness.waypoint(3, h.at(0, 300, altM)));
    }

    /** The raw log's run up to T1: took off to 19.5 m, uploaded the square at 20 m, AUTO for 13 s (SITL: 42.9 m). */
    private static CopterHarness flyingTheFirstLeg() {
        CopterHarness h = new CopterHarness();
        h.readyAndTakeOff(20);
        h.advanceUntil(() -> h.state().relativeAltM() >= 19.5, 30);
        h.upload(square(h, 20));
        h.setMode(CopterMode.AUTO);
        h.advanceSeconds(13);
        return h;
    }

    /**
     * MISSION_SET_CURRENT: SITL answered with MISSION_CURRENT at once (in the same 0.2 s sample) and acknowledged
     * nothing, in AUTO, in GUIDED and after the mission's end (raw log T2, orders-notes a).
     */
    private static void setCurrentShownAtOnce(CopterHarness h, int seq) {
        List<Object> answer = h.send(MissionSetCurrent.builder().targetSystem(1).targetComponent(1).seq(seq).build());
        assertThat(of(answer, MissionCurrent.class)).singleElement().satisfies(c -> assertThat(c.seq()).isEqualTo(seq));
        assertThat(acknowledges(answer)).isFalse();
    }

    /** Flies on for the given time, the copter not moving from where it hovers. */
    private static void hoversFor(CopterHarness h, double seconds) {
        double north = h.northM();
        double east = h.eastM();
        assertThat(fly(h, seconds)).allSatisfy(x -> assertThat(x.groundSpeedMps()).isLessThan(0.1));
        assertThat(Math.hypot(h.northM() - north, h.eastM() - east)).isLessThan(0.3);
    }

    /** T1, then T2 10.4 s later: the square uploaded again 10 m higher, then MISSION_SET_CURRENT 1. */
    private static void uploadHigherThenRestartLegOne(CopterHarness h) {
        h.upload(square(h, 30));
        h.advanceSeconds(10.4);
        setCurrentShownAtOnce(h, 1);
    }

    /**
     * T3: GUIDED, then vx = 8, vz = −2.5 "at 1 Hz" for 6 s, the first 0.2 s after the switch (when SITL's HEARTBEAT
     * showed it); 6.8 s after the switch, when T3b went back to AUTO.
     */
    private static List<Sample> guidedClimbAt8Mps(CopterHarness h) {
        h.setMode(CopterMode.GUIDED);
        return orders(h, new double[] {0.2, 1.2, 2.4, 3.4, 4.6, 5.6}, 6.8,
                () -> h.velocity(MavFrame.MAV_FRAME_LOCAL_NED, 8, 0, -2.5));
    }

    // ---------------------------------------------------------------- 1. velocity targets in GUIDED

    @Test
    void aSingleVelocityTargetIsFlownForAboutThreeSecondsThenTheCopterBrakesAndHoldsWithoutAnAck() {
        CopterHarness h = hoveringAt20m();
        double heading = h.state().headingDeg();
        List<Object> answer = new ArrayList<>();
        List<Sample> s = orders(h, every(1, 1), 12, () -> answer.addAll(h.velocity(MavFrame.MAV_FRAME_LOCAL_NED, 3, 0,
                0)));
        assertThat(acknowledges(answer)).isFalse();
        // SITL, 5 Hz run: 3.04 m/s at 3.2 s, at most 3.45 at 3.8 s (orders-notes: 3.7 after 3.6 s), then it braked
        assertThat(first(s, x -> x.velNorthMps() >= 3.0).s()).isBetween(2.8, 3.8);
        assertThat(max(s, Sample::velNorthMps)).isBetween(3.0, 3.8);
        // SITL: stopped (−0.03 m/s) 6.2 s after the order (orders-notes: 0.2 m/s at 6.0 s), 10.5 m on ...
        Sample stopped = first(s, x -> x.s() > 4 && x.velNorthMps() < 0.1);
        assertThat(stopped.s()).isBetween(5.6, 6.8);
        assertThat(stopped.northM()).isBetween(9.5, 11.5);
        // ... then drifted back to its position target, 1.4 m at up to 0.7 m/s, and held there
        assertThat(-between(s, 6, 12).stream().mapToDouble(Sample::velNorthMps).min().orElseThrow())
                .isBetween(0.4, 0.9);
        assertThat(stopped.northM() - s.get(s.size() - 1).northM()).isBetween(0.8, 2.2);
        h.advanceSeconds(20);
        assertThat(h.state().groundSpeedMps()).isLessThan(0.05);
        assertThat(h.state().relativeAltM()).isCloseTo(20, within(0.05));
        assertThat(h.state().headingDeg()).as("SITL kept its heading, flying north then west").isEqualTo(heading);
    }

    @Test
    void velocityTargetsRepeatedHoldTheSpeedAndTheLastOneTimesOutThreeSecondsAfterIt() {
        CopterHarness h = hoveringAt20m();
        // vy = −3 "at 2 Hz" for 6 s: ten of them, the last 5.4 s after the first
        List<Sample> s = orders(h, every(0.6, 10), 16, () -> h.velocity(MavFrame.MAV_FRAME_LOCAL_NED, 0, -3, 0));
        // SITL (5 Hz run): 2.88 m/s after 3.0 s, 3.61 at most, 3.29 after 6.0 s (orders-notes: a steady 2.9–3.4)
        assertThat(-at(s, 3).velEastMps()).isBetween(2.5, 3.2);
        assertThat(-between(s, 0, 6).stream().mapToDouble(Sample::velEastMps).min().orElseThrow()).isBetween(3.3, 3.9);
        assertThat(-at(s, 6).velEastMps()).isBetween(3.0, 3.5);
        // SITL: still 3.0 m/s 3.2 s after the last one (orders-notes: it kept 2.9 m/s for about 3 s), below 0.3 m/s
        // 5.9 s after it (orders-notes: braked to 0.1 within about 1.5 s), then drifted back at up to 0.6 m/s
        assertThat(-at(s, 5.4 + 3.2).velEastMps()).isBetween(2.7, 3.2);
        assertThat(first(s, x -> x.s() > 6 && -x.velEastMps() < 0.3).s() - 5.4).isBetween(5.0, 6.5);
        assertThat(max(s, Sample::velEastMps)).isBetween(0.3, 0.9);
        assertThat(max(s, x -> Math.abs(x.velNorthMps()) + Math.abs(x.climbMps()))).isLessThan(0.1);
    }

    @Test
    void guidedAskedForAgainInGuidedChangesNothingTheVelocityFlownGoesOn() {
        CopterHarness h = hoveringAt20m();
        // SITL 3.5.7 (2026-12-20, 1 Hz vx = 8 from a hover, then SET_MODE GUIDED four times 0.5 s apart with the
        // velocity kept): ACKed each time, 8.5 m/s before, 8.4, 8.3, 8.3, 8.2 m/s during: 3.5's set_mode returns at once
        // for the mode it is in, nothing is entered again. So a GUIDED asked for alone keeps the velocity target too.
        orders(h, every(1, 8), 7.5, () -> h.velocity(MavFrame.MAV_FRAME_LOCAL_NED, 8, 0, 0));
        double before = h.state().velocityNorthMps();
        List<Sample> s = orders(h, every(0.5, 3), 2, () -> h.setMode(CopterMode.GUIDED));
        assertThat(before).isGreaterThan(7.0);
        assertThat(s).allSatisfy(x -> assertThat(x.velNorthMps()).isGreaterThan(7.0));
    }

    @Test
    void aVelocityTargetFromCruiseRampsAtTheHorizontalAccelerationBeyondWpnavSpeedAndOvershoots() {
        CopterHarness h = flyingTheFirstLeg();
        uploadHigherThenRestartLegOne(h);
        h.advanceSeconds(12.6);
        assertThat(h.state().groundSpeedMps()).isCloseTo(5, within(0.1));
        List<Sample> s = guidedClimbAt8Mps(h);
        // raw log T3 (1 Hz), seconds after SET_MODE GUIDED: 4.7, 6.3, 8.0, 9.2, 8.4, 8.2 m/s, with WPNAV_SPEED 5
        double[][] sitl = {{1.2, 4.7}, {2.4, 6.3}, {3.4, 8.0}, {4.6, 9.2}, {5.6, 8.4}, {6.8, 8.2}};
        for (double[] t : sitl) {
            assertThat(at(s, t[0]).velNorthMps()).as("at %.1f s", t[0]).isCloseTo(t[1], withPercentage(10));
        }
        // climbing at the commanded 2.5 m/s within about a second and on (SITL: 2.3 at 1.2 s, then 2.4–2.5)
        assertThat(at(s, 1.2).climbMps()).isBetween(2.2, 2.6);
        assertThat(between(s, 2, 6.8)).allSatisfy(x -> assertThat(x.climbMps()).isBetween(2.3, 2.6));
    }

    @Test
    void aVerticalVelocityIsFlownAtTheCommandedRateNotCappedAtPilotVelzMax() {
        CopterHarness h = hoveringAt20m();
        // vz = −4, then +3, "at 2 Hz" for 5 s: nine of each, the last 4.8 s after the first
        List<Sample> up = orders(h, every(0.6, 9), 10.6, () -> h.velocity(MavFrame.MAV_FRAME_LOCAL_NED, 0, 0, -4));
        // SITL (5 Hz run): 1.22 m/s up after 0.6 s, 2.92 after 1.2 s, then a steady 3.85–3.87 m/s; 3.5 limits only
        // the pull toward the altitude target to PILOT_VELZ_MAX (2.5 m/s), not the commanded rate
        assertThat(at(up, 0.6).climbMps()).isBetween(1.0, 1.8);
        assertThat(at(up, 1.2).climbMps()).isBetween(2.5, 3.3);
        assertThat(between(up, 3, 7.8)).allSatisfy(x -> assertThat(x.climbMps()).isBetween(3.7, 4.1));
        // SITL: stopped climbing (−0.13 m/s) 4.6 s after the last one
        assertThat(first(up, x -> x.s() > 5 && x.climbMps() < 0.1).s() - 4.8).isBetween(4.0, 5.2);
        List<Sample> down = orders(h, every(0.6, 9), 10.6, () -> h.velocity(MavFrame.MAV_FRAME_LOCAL_NED, 0, 0, 3));
        // SITL: a steady 2.86–2.89 m/s down, beyond WPNAV_SPEED_DN's 1.5, stopped 4.2 s after the last one
        assertThat(between(down, 2, 7.8)).allSatisfy(x -> assertThat(-x.climbMps()).isBetween(2.7, 3.1));
        assertThat(first(down, x -> x.s() > 5 && x.climbMps() > -0.1).s() - 4.8).isBetween(3.6, 4.8);
        assertThat(max(up, Sample::groundSpeedMps)).as("no horizontal motion").isLessThan(0.05);
    }

    @Test
    void aBodyFrameVelocityIsTurnedByTheHeading() {
        CopterHarness h = hoveringAt20m();
        assertThat(h.state().headingDeg()).isEqualTo(90);
        // BODY_NED vx = 2 "at 2 Hz" for 4 s: seven of them
        List<Sample> s = orders(h, every(0.6, 7), 6, () -> h.velocity(MavFrame.MAV_FRAME_BODY_NED, 2, 0, 0));
        // SITL, yawed to 90° (5 Hz run): east at 2.43 m/s at most (2.4 s), 2.13 at 4.8 s, 2.01 at 6 s (orders-notes,
        // a single one: 2.0–2.3 m/s); the emulator, slower to start here, peaks at 2.6 m/s a second later
        assertThat(max(s, Sample::velEastMps)).isBetween(2.1, 2.7);
        assertThat(between(s, 4.8, 6)).allSatisfy(x -> assertThat(x.velEastMps()).isBetween(1.9, 2.4));
        assertThat(max(s, x -> Math.abs(x.velNorthMps()))).isLessThan(0.05);
    }

    @Test
    void velocityTargetsAreIgnoredOutsideGuided() {
        CopterHarness ordered = flyingTheFirstLeg();
        CopterHarness left = flyingTheFirstLeg();
        assertThat(acknowledges(ordered.velocity(MavFrame.MAV_FRAME_LOCAL_NED, 0, 5, -2))).isFalse();
        ordered.advanceSeconds(5);
        left.advanceSeconds(5);
        assertThat(ordered.state()).as("AUTO flies on as if nothing came").isEqualTo(left.state());
    }

    @Test
    void aGlobalPositionTargetIsAGuidedGoToAlongA3dLegWithoutAnAnswer() {
        CopterHarness h = new CopterHarness();
        h.readyAndTakeOff(43.8);
        h.advanceUntil(() -> h.state().relativeAltM() >= 43.75, 30);
        h.advanceSeconds(3);
        GeoPoint target = h.at(100, 0, 25);
        // orders-notes d: frame 6 (GLOBAL_RELATIVE_ALT_INT), mask 0x0FF8 (position only), 100 m north, 43.8 → 25 m
        List<Object> answer = h.send(SetPositionTargetGlobalInt.builder().targetSystem(1).targetComponent(1)
                .coordinateFrame(EnumValue.of(MavFrame.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT))
                .typeMask(EnumValue.create(0x0FF8)).latInt((int) Math.round(target.latDeg() * 1e7))
                .lonInt((int) Math.round(target.lonDeg() * 1e7)).alt(25).build());
        assertThat(acknowledges(answer)).isFalse();
        List<Sample> s = fly(h, 60);
        ToDoubleFunction<Sample> distance = x -> Math.sqrt(Math.pow(100 - x.northM(), 2) + Math.pow(x.eastM(), 2)
                + Math.pow(25 - x.altM(), 2));
        // SITL: 3-D distance < 5 m after 30.2 s, < 2 m after 31.2 s, < 1 m after 31.6 s
        assertThat(first(s, x -> distance.applyAsDouble(x) < 5).s()).isCloseTo(30.2, withPercentage(10));
        assertThat(first(s, x -> distance.applyAsDouble(x) < 1).s()).isCloseTo(31.6, withPercentage(10));
        // a straight line down: halfway along, halfway down (orders-notes b-iii: 3.5 glides linearly)
        assertThat(first(s, x -> x.northM() >= 50).altM()).isCloseTo(34.4, within(2.0));
        assertThat(h.receivedOf(MissionItemReached.class)).as("SITL reports no arrival").isEmpty();
    }

    // ---------------------------------------------------------------- 2. GLOBAL_POSITION_INT.vz

    /** GLOBAL_POSITION_INT.vz and VFR_HUD.climb (cm/s and m/s) in the middle of a 20 m take-off, then of a LAND. */
    private static double[][] verticalTelemetry(EmulatorOptions options) {
        CopterHarness h = new CopterHarness(options);
        h.requestStreams(10);
        h.advanceSeconds(36);
        h.setMode(CopterMode.GUIDED);
        h.command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 1, 0, 0);
        h.command(MavCmd.MAV_CMD_NAV_TAKEOFF, 0, 0, 20);
        h.advanceUntil(() -> h.state().relativeAltM() > 10, 30);
        h.received.clear();
        h.advanceSeconds(0.5);
        double[] climbing = {lastOf(h, GlobalPositionInt.class).vz(), lastOf(h, VfrHud.class).climb()};
        h.advanceUntil(() -> h.state().relativeAltM() > 19.9, 30);
        h.setMode(CopterMode.LAND);
        h.advanceSeconds(4);
        h.received.clear();
        h.advanceSeconds(0.5);
        double[] descending = {lastOf(h, GlobalPositionInt.class).vz(), lastOf(h, VfrHud.class).climb()};
        return new double[][] {climbing, descending};
    }

    private static <T> T lastOf(CopterHarness h, Class<T> type) {
        List<T> all = h.receivedOf(type);
        return all.get(all.size() - 1);
    }

    @Test
    void globalPositionIntVzIsPositiveWhileClimbingAs357SendsIt() {
        double[][] v = verticalTelemetry(EmulatorOptions.arduCopter357());
        // SITL 3.5.7: +2.4 m/s while climbing at 2.5 (raw log T3), −0.6 while descending at 0.6 (T3b); against
        // the MAVLink spec's positive down
        assertThat(v[0][0]).as("vz climbing at 2.5 m/s, cm/s").isBetween(230.0, 260.0);
        assertThat(v[1][0]).as("vz descending at 1.5 m/s, cm/s").isBetween(-160.0, -140.0);
        assertThat(v[0][1]).as("VFR_HUD.climb").isBetween(2.3, 2.6);
        assertThat(v[1][1]).as("VFR_HUD.climb").isBetween(-1.6, -1.4);
    }

    @Test
    void newerFirmwareSendsVzPositiveDownAsTheSpecSays() {
        double[][] v = verticalTelemetry(EmulatorOptions.arduCopter4());
        assertThat(v[0][0]).isBetween(-260.0, -230.0);
        assertThat(v[1][0]).isBetween(140.0, 160.0);
        assertThat(v[0][1]).as("VFR_HUD.climb stays positive up").isBetween(2.3, 2.6);
    }

    // ---------------------------------------------------------------- 3. a mission uploaded again in AUTO

    @Test
    void aMissionUploadedAgainInAutoIsTakenButTheLegBeingFlownStaysAsItWas() {
        CopterHarness h = flyingTheFirstLeg();
        double altM = h.state().relativeAltM();
        List<Object> answer = h.upload(square(h, 30));
        // raw log T1: MISSION_ACK 0, then 10+ s level at 19.5 m toward item 1, MISSION_CURRENT still 1
        assertThat(of(answer, MissionAck.class)).singleElement()
                .satisfies(a -> assertThat(a.type().entry()).isEqualTo(MavMissionResult.MAV_MISSION_ACCEPTED));
        List<Sample> s = fly(h, 11);
        assertThat(s).allSatisfy(x -> {
            assertThat(x.altM()).isCloseTo(altM, within(0.3));
            assertThat(x.groundSpeedMps()).isBetween(4.8, 5.1);
        });
        assertThat(h.state().currentWaypoint()).isEqualTo(1);
        assertThat(h.receivedOf(MissionCurrent.class)).last().satisfies(c -> assertThat(c.seq()).isEqualTo(1));
        // the stored items are the new ones, and the next leg flies to its new altitude (orders-notes b-i)
        List<Object> item1 = h.send(MissionRequest.builder().targetSystem(1).targetComponent(1).seq(1).build());
        assertThat(of(item1, io.dronefleet.mavlink.common.MissionItem.class)).singleElement()
                .satisfies(i -> assertThat(i.z()).isEqualTo(30f));
        h.advanceUntil(() -> h.state().currentWaypoint() == 2, 120);
        h.advanceSeconds(40);
        assertThat(h.state().relativeAltM()).isBetween(24.0, 30.5);
    }

    // ---------------------------------------------------------------- 4. MISSION_SET_CURRENT

    @Test
    void missionSetCurrentInAutoRestartsTheLegAtOnceAsAStraight3dLineFromWhereTheCopterIs() {
        CopterHarness h = flyingTheFirstLeg();
        uploadHigherThenRestartLegOne(h);
        List<Sample> s = fly(h, 12.6);
        // raw log T2: up the ~200 m left at 0.2–0.3 m/s (19.5 → 22.6 m in 12.6 s), keeping 5.0 m/s horizontally
        assertThat(between(s, 3, 12.6)).allSatisfy(x -> {
            assertThat(x.climbMps()).isBetween(0.2, 0.3);
            assertThat(x.groundSpeedMps()).isBetween(4.9, 5.1);
        });
        assertThat(s.get(s.size() - 1).altM() - s.get(0).altM()).isBetween(2.3, 3.5);
    }

    @Test
    void missionSetCurrentInGuidedOnlyMovesTheCurrentItemAndAutoThenFliesThere() {
        CopterHarness h = flyingTheFirstLeg();
        h.setMode(CopterMode.GUIDED);
        h.advanceSeconds(15);
        double north = h.northM();
        // orders-notes a: in GUIDED, MISSION_CURRENT reads the item at once and the copter does not move ...
        setCurrentShownAtOnce(h, 3);
        hoversFor(h, 10);
        // ... and the next switch to AUTO flies to that item, not the one it was flying to
        h.setMode(CopterMode.AUTO);
        h.advanceSeconds(30);
        assertThat(h.state().currentWaypoint()).isEqualTo(3);
        assertThat(h.eastM()).as("toward item 3, 300 m east").isGreaterThan(50);
        assertThat(h.northM()).isLessThan(north);
    }

    @Test
    void missionSetCurrentOnceTheMissionHasEndedOnlyMovesTheCurrentItem() {
        CopterHarness h = new CopterHarness();
        h.readyAndTakeOff(20);
        h.upload(List.of(CopterHarness.waypoint(0, CopterHarness.HOME), CopterHarness.waypoint(1, h.at(100, 0, 20))));
        h.setMode(CopterMode.AUTO);
        h.advanceUntil(() -> !h.receivedOf(MissionItemReached.class).isEmpty(), 120);
        h.advanceSeconds(15);
        // orders-notes a: after the last item, MISSION_CURRENT changed at once; the copter hovered on for 100 s
        setCurrentShownAtOnce(h, 1);
        hoversFor(h, 20);
    }

    // ---------------------------------------------------------------- 5. back to AUTO from GUIDED

    @Test
    void backToAutoFromAGuidedClimbResumesTheItemAsAStraightLegDownToItsAltitude() {
        CopterHarness h = flyingTheFirstLeg();
        uploadHigherThenRestartLegOne(h);
        h.advanceSeconds(12.6);
        guidedClimbAt8Mps(h);
        double entryAltM = h.state().relativeAltM();
        h.setMode(CopterMode.AUTO);
        List<Sample> s = fly(h, 10.8);
        // raw log T3b: in at 37.7 m climbing 2.4 m/s, it rose to 40.1 m (the climb braked: AC_WPNav's leg starts
        // at the stopping point), then descended at 0.6 m/s toward item 1's 30 m, 3.7 → 4.5 m/s horizontally
        assertThat(max(s, Sample::altM) - entryAltM).isBetween(1.5, 3.5);
        assertThat(between(s, 5, 10.8)).allSatisfy(x -> {
            assertThat(-x.climbMps()).isBetween(0.4, 0.9);
            assertThat(x.groundSpeedMps()).isBetween(3.5, 4.8);
        });
        assertThat(h.state().currentWaypoint()).isEqualTo(1);
        // the line to the item at its 30 m: what is left to descend over what is left to fly, at that speed
        Sample last = s.get(s.size() - 1);
        assertThat(-last.climbMps() / last.groundSpeedMps())
                .isCloseTo((last.altM() - 30) / (300 - last.northM()), within(0.03));
    }
}
