package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.collisionsim.vehicle.emulator.CopterHarness.of;

import io.dronefleet.mavlink.ardupilotmega.EkfStatusReport;
import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MavResult;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionClearAll;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionItem;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionItemReached;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import io.dronefleet.mavlink.common.MissionRequestList;
import io.dronefleet.mavlink.common.ParamRequestRead;
import io.dronefleet.mavlink.common.ParamValue;
import io.dronefleet.mavlink.common.RcChannelsOverride;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.minimal.Heartbeat;
import java.util.List;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.geo.Geodesy;
import org.collisionsim.mavlink.CopterMode;
import org.junit.jupiter.api.Test;

/** Every SITL behaviour the emulator promises, on simulated time only. */
class EmulatedCopterTest {

    private static final GeoPoint NORTH_200 = new GeoPoint(CopterHarness.HOME.latDeg() + 200 / 111_195.0,
            CopterHarness.HOME.lonDeg(), 20);

    private static RcChannelsOverride throttle(int pwm) {
        return RcChannelsOverride.builder().targetSystem(1).targetComponent(1).chan1Raw(65535).chan2Raw(65535)
                .chan3Raw(pwm).chan4Raw(65535).build();
    }

    private static Heartbeat lastHeartbeat(CopterHarness h) {
        List<Heartbeat> hbs = h.receivedOf(Heartbeat.class);
        return hbs.get(hbs.size() - 1);
    }

    @Test
    void sendsOnlyHeartbeatsUntilStreamsAreRequestedAndStopsOnRequest() {
        CopterHarness h = new CopterHarness();
        h.advanceSeconds(5);
        assertThat(h.received).allMatch(m -> m instanceof Heartbeat).hasSizeBetween(5, 6);
        Heartbeat hb = lastHeartbeat(h);
        assertThat(hb.type().value()).isEqualTo(2);
        assertThat(hb.autopilot().value()).isEqualTo(3);
        assertThat(hb.customMode()).isEqualTo(0);

        h.requestStreams(10);
        h.received.clear();
        h.advanceSeconds(2);
        assertThat(h.receivedOf(GlobalPositionInt.class)).hasSizeBetween(19, 21);
        assertThat(h.receivedOf(EkfStatusReport.class)).isNotEmpty();
        assertThat(h.receivedOf(MissionCurrent.class)).isNotEmpty();

        h.send(RequestDataStream.builder().targetSystem(1).reqStreamId(0).reqMessageRate(10).startStop(0).build());
        h.received.clear();
        h.advanceSeconds(2);
        assertThat(h.received).allMatch(m -> m instanceof Heartbeat);
    }

    @Test
    void ekfFlagsTurnReadyAfterTheWarmUpAndArmingIsRefusedBefore() {
        CopterHarness h = new CopterHarness();
        h.requestStreams(10);
        h.setMode(CopterMode.STABILIZE);
        assertThat(h.command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 1, 0, 0)).isEqualTo(MavResult.MAV_RESULT_FAILED);
        assertThat(h.receivedOf(Statustext.class)).anyMatch(s -> s.text().startsWith("PreArm:"));
        h.advanceSeconds(30);
        List<EkfStatusReport> early = h.receivedOf(EkfStatusReport.class);
        assertThat(early.get(early.size() - 1).flags().value()).isEqualTo(229);
        h.advanceSeconds(6);
        List<EkfStatusReport> late = h.receivedOf(EkfStatusReport.class);
        assertThat(late.get(late.size() - 1).flags().value()).isEqualTo(895);
        assertThat(h.command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 1, 0, 0)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
        h.advanceSeconds(1);
        assertThat(lastHeartbeat(h).baseMode().value() & 128).isEqualTo(128);
    }

    @Test
    void warmUpIsConfigurable() {
        CopterHarness h = new CopterHarness(EmulatorOptions.arduCopter357().withGpsWarmup(java.time.Duration.ZERO));
        assertThat(h.command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 1, 0, 0)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
    }

    @Test
    void setModeIsConfirmedByHeartbeatAndDoSetModeIsUnsupportedLikeCopter35() {
        CopterHarness h = new CopterHarness();
        h.advanceSeconds(36);
        h.setMode(CopterMode.GUIDED);
        h.advanceSeconds(1.1);
        assertThat(lastHeartbeat(h).customMode()).isEqualTo(4);
        assertThat(lastHeartbeat(h).baseMode().value() & 1).isEqualTo(1);
        assertThat(h.command(MavCmd.MAV_CMD_DO_SET_MODE, 1, 5, 0)).isEqualTo(MavResult.MAV_RESULT_UNSUPPORTED);
        h.advanceSeconds(1.1);
        assertThat(lastHeartbeat(h).customMode()).isEqualTo(4);
    }

    @Test
    void doSetModeWorksWhenTheFirmwareSupportsIt() {
        CopterHarness h = new CopterHarness(EmulatorOptions.arduCopter4());
        h.advanceSeconds(36);
        assertThat(h.command(MavCmd.MAV_CMD_DO_SET_MODE, 1, 5, 0)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
        assertThat(h.state().mode()).isEqualTo(CopterMode.LOITER);
    }

    @Test
    void takeOffIsRefusedUnlessGuidedAndArmed() {
        CopterHarness h = new CopterHarness();
        h.advanceSeconds(36);
        h.setMode(CopterMode.GUIDED);
        assertThat(h.command(MavCmd.MAV_CMD_NAV_TAKEOFF, 0, 0, 20)).isEqualTo(MavResult.MAV_RESULT_FAILED);
        h.setMode(CopterMode.LOITER);
        h.command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 1, 0, 0);
        assertThat(h.command(MavCmd.MAV_CMD_NAV_TAKEOFF, 0, 0, 20)).isEqualTo(MavResult.MAV_RESULT_FAILED);
        h.setMode(CopterMode.GUIDED);
        assertThat(h.command(MavCmd.MAV_CMD_NAV_TAKEOFF, 0, 0, 20)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
        h.advanceSeconds(15);
        assertThat(h.state().relativeAltM()).isCloseTo(20, within(0.5));
        h.advanceSeconds(30);
        assertThat(h.state().armed()).isTrue();
    }

    @Test
    void armedInGuidedWithoutTakeOffDisarmsAfterTenSeconds() {
        CopterHarness h = new CopterHarness();
        h.advanceSeconds(36);
        h.setMode(CopterMode.GUIDED);
        h.command(MavCmd.MAV_CMD_COMPONENT_ARM_DISARM, 1, 0, 0);
        h.advanceSeconds(9.5);
        assertThat(h.state().armed()).isTrue();
        h.advanceSeconds(1);
        assertThat(h.state().armed()).isFalse();
    }

    @Test
    void unknownCommandsAreUnsupported() {
        CopterHarness h = new CopterHarness();
        assertThat(h.command(MavCmd.MAV_CMD_DO_SET_SERVO, 1, 1500, 0)).isEqualTo(MavResult.MAV_RESULT_UNSUPPORTED);
    }

    @Test
    void messagesForAnotherSystemAreIgnored() {
        CopterHarness h = new CopterHarness();
        assertThat(h.send(CommandLong.builder().targetSystem(7).command(MavCmd.MAV_CMD_DO_SET_SERVO).build()))
                .isEmpty();
    }

    @Test
    void paramSetIsEchoedAndParamsCanBeRead() {
        CopterHarness h = new CopterHarness();
        h.setParam("BATT_CAPACITY", 500_000_000f);
        ParamValue echo = h.receivedOf(ParamValue.class).get(0);
        assertThat(echo.paramId()).isEqualTo("BATT_CAPACITY");
        assertThat(echo.paramValue()).isEqualTo(500_000_000f);
        List<ParamValue> read = of(h.send(ParamRequestRead.builder().targetSystem(1).paramId("WPNAV_SPEED")
                .paramIndex(-1).build()), ParamValue.class);
        assertThat(read).singleElement().satisfies(p -> assertThat(p.paramValue()).isEqualTo(500f));
        assertThat(h.send(ParamRequestRead.builder().targetSystem(1).paramId("NO_SUCH").paramIndex(-1).build()))
                .isEmpty();
    }

    @Test
    void doChangeSpeedIsAcceptedAndSetsTheMissionSpeed() {
        CopterHarness h = new CopterHarness();
        assertThat(h.command(MavCmd.MAV_CMD_DO_CHANGE_SPEED, 1, 7.5f, 0)).isEqualTo(MavResult.MAV_RESULT_ACCEPTED);
        assertThat(h.copter.param("WPNAV_SPEED")).isEqualTo(750f);
        assertThat(h.command(MavCmd.MAV_CMD_DO_CHANGE_SPEED, 1, -1, 0)).isEqualTo(MavResult.MAV_RESULT_FAILED);
    }

    private static List<MissionItem> mission() {
        return List.of(CopterHarness.waypoint(0, CopterHarness.HOME), CopterHarness.waypoint(1, NORTH_200),
                CopterHarness.item(2, MavCmd.MAV_CMD_NAV_LAND, 0, 0, 0, 0, 0));
    }

    @Test
    void missionUploadAsksWithMissionRequestForEverySeqAndAcks() {
        CopterHarness h = new CopterHarness();
        List<Object> first = h.send(MissionCount.builder().targetSystem(1).count(3).build());
        assertThat(of(first, MissionRequest.class)).singleElement().satisfies(r -> {
            assertThat(r.seq()).isZero();
            assertThat(r.targetSystem()).isEqualTo(255);
        });
        List<MissionItem> items = mission();
        assertThat(of(h.send(items.get(0)), MissionRequest.class).get(0).seq()).isEqualTo(1);
        assertThat(of(h.send(items.get(1)), MissionRequest.class).get(0).seq()).isEqualTo(2);
        List<MissionAck> acks = of(h.send(items.get(2)), MissionAck.class);
        assertThat(acks).singleElement().satisfies(a ->
                assertThat(a.type().entry()).isEqualTo(MavMissionResult.MAV_MISSION_ACCEPTED));
        assertThat(h.receivedOf(MissionRequestInt.class)).isEmpty();
    }

    @Test
    void missionUploadReRequestsAnItemThatDoesNotCome() {
        CopterHarness h = new CopterHarness();
        h.send(MissionCount.builder().targetSystem(1).count(3).build());
        h.send(mission().get(0));
        h.advanceSeconds(1.0);
        assertThat(h.receivedOf(MissionRequest.class)).hasSize(2);
        h.advanceSeconds(0.6);
        assertThat(h.receivedOf(MissionRequest.class)).hasSize(3).last().satisfies(r -> assertThat(r.seq()).isEqualTo(1));
    }

    @Test
    void newerFirmwareAsksWithMissionRequestInt() {
        CopterHarness h = new CopterHarness(EmulatorOptions.arduCopter4());
        assertThat(of(h.send(MissionCount.builder().targetSystem(1).count(3).build()), MissionRequestInt.class))
                .hasSize(1);
    }

    @Test
    void missionDownloadAnswersEachRequestKindWithTheMatchingItemKind() {
        CopterHarness h = new CopterHarness();
        h.upload(mission());
        List<MissionCount> count = of(h.send(MissionRequestList.builder().targetSystem(1).build()), MissionCount.class);
        assertThat(count).singleElement().satisfies(c -> assertThat(c.count()).isEqualTo(3));
        MissionItem home = of(h.send(MissionRequest.builder().targetSystem(1).seq(0).build()), MissionItem.class).get(0);
        assertThat(home.x()).isCloseTo((float) CopterHarness.HOME.latDeg(), within(1e-5f));
        MissionItemInt wp = of(h.send(MissionRequestInt.builder().targetSystem(1).seq(1).build()), MissionItemInt.class)
                .get(0);
        assertThat(wp.x() / 1e7).isCloseTo(NORTH_200.latDeg(), within(1e-5));
        assertThat(wp.z()).isEqualTo(20f);

        List<MissionAck> cleared = of(h.send(MissionClearAll.builder().targetSystem(1).build()), MissionAck.class);
        assertThat(cleared).singleElement().satisfies(a -> assertThat(a.type().value()).isZero());
        assertThat(of(h.send(MissionRequestList.builder().targetSystem(1).build()), MissionCount.class).get(0).count())
                .isEqualTo(1);
    }

    @Test
    void missionSetCurrentIsAnsweredWithMissionCurrent() {
        CopterHarness h = new CopterHarness();
        h.upload(mission());
        h.setCurrent(1);
        assertThat(h.receivedOf(MissionCurrent.class)).last().satisfies(c -> assertThat(c.seq()).isEqualTo(1));
    }

    @Test
    void guidedGoToIsAckedAndFlownOnlyInGuided() {
        CopterHarness h = new CopterHarness();
        h.readyAndTakeOff(20);
        MissionItem go = MissionItem.builder().targetSystem(1).seq(0)
                .frame(io.dronefleet.mavlink.common.MavFrame.MAV_FRAME_GLOBAL_RELATIVE_ALT)
                .command(MavCmd.MAV_CMD_NAV_WAYPOINT).current(2).autocontinue(0)
                .x((float) NORTH_200.latDeg()).y((float) NORTH_200.lonDeg()).z(20).build();
        assertThat(of(h.send(go), MissionAck.class)).singleElement()
                .satisfies(a -> assertThat(a.type().value()).isZero());
        double t = h.advanceUntil(() -> Geodesy.horizontalDistanceM(h.state().position(), NORTH_200) < 2, 120);
        assertThat(t).isBetween(20.0, 60.0);
        h.setMode(CopterMode.LOITER);
        assertThat(of(h.send(go), MissionAck.class).get(0).type().value()).isNotZero();
    }

    @Test
    void loiterWithoutThrottleDescendsFrom19mWithin10s() {
        CopterHarness h = new CopterHarness();
        h.readyAndTakeOff(19.5);
        h.advanceSeconds(5);
        h.setMode(CopterMode.LOITER);
        assertThat(h.advanceUntil(() -> h.copter.onGround(), 10)).isBetween(5.0, 10.0);
    }

    @Test
    void repeatedThrottleOverrideHoldsAltitudeInLoiterAndExpiresWithoutRepetition() {
        CopterHarness h = new CopterHarness();
        h.readyAndTakeOff(20);
        h.advanceSeconds(5);
        h.send(throttle(1500));
        h.setMode(CopterMode.LOITER);
        for (int i = 0; i < 40; i++) {
            h.advanceSeconds(0.5);
            h.send(throttle(1500));
        }
        assertThat(h.state().relativeAltM()).isCloseTo(20, within(0.5));
        h.advanceSeconds(3);
        assertThat(h.state().relativeAltM()).isLessThan(17);
    }

    @Test
    void brakeStopsAndHolds() {
        CopterHarness h = new CopterHarness();
        h.readyAndTakeOff(20);
        h.setParam("WPNAV_SPEED", 1000);
        h.upload(mission());
        h.setCurrent(1);
        h.setMode(CopterMode.AUTO);
        h.advanceSeconds(20);
        assertThat(h.state().groundSpeedMps()).isGreaterThan(8);
        h.setMode(CopterMode.BRAKE);
        h.advanceSeconds(4);
        GeoPoint stopped = h.state().position();
        assertThat(h.state().groundSpeedMps()).isLessThan(0.3);
        h.advanceSeconds(10);
        assertThat(Geodesy.horizontalDistanceM(stopped, h.state().position())).isLessThan(0.5);
        assertThat(h.state().relativeAltM()).isCloseTo(20, within(0.5));
    }

    @Test
    void landDescendsAndDisarmsShortlyAfterTouchdown() {
        CopterHarness h = new CopterHarness();
        h.readyAndTakeOff(20);
        h.setMode(CopterMode.LAND);
        double touchdown = h.advanceUntil(() -> h.copter.onGround(), 60);
        // 10 m at WPNAV_SPEED_DN 1.5 m/s, then 10 m at LAND_SPEED 0.5 m/s
        assertThat(touchdown).isBetween(26.0, 31.0);
        assertThat(h.state().armed()).isTrue();
        assertThat(h.advanceUntil(() -> !h.state().armed(), 5)).isBetween(0.8, 2.0);
    }

    @Test
    void autoFliesTheMissionReportingReachedAndCurrentThenLands() {
        CopterHarness h = new CopterHarness();
        h.readyAndTakeOff(20);
        h.upload(List.of(CopterHarness.waypoint(0, CopterHarness.HOME),
                CopterHarness.item(1, MavCmd.MAV_CMD_DO_CHANGE_SPEED, 0, 0, 0, 0, 8),
                CopterHarness.waypoint(2, NORTH_200),
                CopterHarness.item(3, MavCmd.MAV_CMD_NAV_LAND, 0, 0, 0, 0, 0)));
        h.setCurrent(1);
        h.setMode(CopterMode.AUTO);
        assertThat(h.copter.param("WPNAV_SPEED")).isEqualTo(800f);
        assertThat(h.receivedOf(MissionCurrent.class)).last().satisfies(c -> assertThat(c.seq()).isEqualTo(2));
        assertThat(h.advanceUntil(() -> !h.receivedOf(MissionItemReached.class).isEmpty(), 120)).isPositive();
        assertThat(h.receivedOf(MissionItemReached.class).get(0).seq()).isEqualTo(2);
        assertThat(h.receivedOf(MissionCurrent.class)).last().satisfies(c -> assertThat(c.seq()).isEqualTo(3));
        assertThat(h.advanceUntil(() -> !h.state().armed(), 60)).isPositive();
        // as 3.5 does: the last waypoint is "fast", reached a leash (32.5 m at 8 m/s) short, and the landing brakes
        // there (SITL at 10 m/s landed 43 m short)
        assertThat(Geodesy.horizontalDistanceM(h.state().position(), NORTH_200)).isBetween(15.0, 35.0);
    }

    @Test
    void autoResumedOnTheGroundLiftsOffAlongTheLegToTheWaypoint() {
        // a copter that sank to the ground in LOITER without throttle (lost overrides) and is sent back to AUTO
        // before it disarms; not measured on SITL: 3.5's waypoint controller runs on the ground too, its target
        // climbing along the leg from where the copter stands
        CopterHarness h = new CopterHarness();
        h.readyAndTakeOff(5);
        h.upload(List.of(CopterHarness.waypoint(0, CopterHarness.HOME), CopterHarness.waypoint(1, NORTH_200)));
        h.setMode(CopterMode.AUTO);
        h.advanceSeconds(10);
        h.setMode(CopterMode.LOITER);
        assertThat(h.advanceUntil(() -> h.copter.onGround(), 20)).isPositive();
        h.advanceSeconds(3);
        h.setMode(CopterMode.AUTO);
        h.advanceSeconds(30);
        assertThat(h.state().armed()).isTrue();
        assertThat(h.state().relativeAltM()).as("climbing along the leg to 20 m").isGreaterThan(5);
        assertThat(h.northM()).isGreaterThan(100);
    }

    @Test
    void missionEndWithoutLandHoldsPosition() {
        CopterHarness h = new CopterHarness();
        h.readyAndTakeOff(20);
        h.upload(List.of(CopterHarness.waypoint(0, CopterHarness.HOME), CopterHarness.waypoint(1, NORTH_200)));
        h.setCurrent(1);
        h.setMode(CopterMode.AUTO);
        h.advanceUntil(() -> !h.receivedOf(MissionItemReached.class).isEmpty(), 120);
        h.advanceSeconds(30);
        assertThat(h.state().armed()).isTrue();
        assertThat(h.state().relativeAltM()).isCloseTo(20, within(0.5));
        assertThat(Geodesy.horizontalDistanceM(h.state().position(), NORTH_200)).isLessThan(2.5);
    }
}
