package org.collisionsim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MavResult;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import io.dronefleet.mavlink.common.MissionRequestList;
import io.dronefleet.mavlink.common.SetMode;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavState;
import io.dronefleet.mavlink.minimal.MavType;
import io.dronefleet.mavlink.util.EnumValue;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import org.collisionsim.clock.ManualClock;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mission.MissionItem;
import org.junit.jupiter.api.Test;

class CommandTrackerTest {

    private final ManualClock clock = new ManualClock();
    private final FakeLink link = new FakeLink(clock);
    private final CommandTracker tracker = new CommandTracker(clock, Duration.ofMillis(1500), 3);

    private static final List<MissionItem> MISSION = List.of(
            MissionItem.waypoint(new GeoPoint(39.48, -0.35, 0)),
            MissionItem.waypoint(new GeoPoint(39.481, -0.349, 20)),
            MissionItem.waypoint(new GeoPoint(39.482, -0.348, 20)),
            MissionItem.landHere());

    static Heartbeat heartbeat(CopterMode mode) {
        return Heartbeat.builder().type(MavType.MAV_TYPE_QUADROTOR).autopilot(MavAutopilot.MAV_AUTOPILOT_ARDUPILOTMEGA)
                .baseMode(EnumValue.create(0)).systemStatus(MavState.MAV_STATE_STANDBY).customMode(mode.customMode()).build();
    }

    static CommandAck ack(int command, MavResult result) {
        return CommandAck.builder().command(EnumValue.<MavCmd>create(command)).result(result).build();
    }

    private <T> CompletableFuture<T> start(Order<T> order) {
        tracker.submit(order);
        tracker.onPacket(heartbeat(CopterMode.STABILIZE), link);
        return order.future;
    }

    private void timeout() {
        clock.advanceMillis(1501);
        tracker.tick(link);
    }

    @Test
    void anOrderWaitsForTheDronesNextPacketThenCompletesOnItsAck() {
        CommandOrder takeOff = new CommandOrder("take-off", CommandOrder.CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 20);
        tracker.submit(takeOff);
        assertThat(link.sent).isEmpty();

        tracker.onPacket(heartbeat(CopterMode.GUIDED), link);
        CommandLong sent = link.sentOf(CommandLong.class).get(0);
        assertThat(sent.command().value()).isEqualTo(22);
        assertThat(sent.param7()).isEqualTo(20f);

        tracker.onPacket(ack(CommandOrder.CMD_DO_CHANGE_SPEED, MavResult.MAV_RESULT_ACCEPTED), link);
        assertThat(takeOff.future).isNotDone(); // an ack for another command
        tracker.onPacket(ack(22, MavResult.MAV_RESULT_ACCEPTED), link);
        assertThat(takeOff.future).isCompletedWithValue(CommandResult.OK);
        assertThat(tracker.idle()).isTrue();
    }

    @Test
    void refusedCommandIsDenied() {
        var f = start(new CommandOrder("take-off", CommandOrder.CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 20));
        tracker.onPacket(ack(22, MavResult.MAV_RESULT_DENIED), link);
        assertThat(f).isCompletedWithValue(CommandResult.DENIED);
    }

    @Test
    void unansweredCommandIsResentThenTimesOut() {
        var f = start(new CommandOrder("speed", CommandOrder.CMD_DO_CHANGE_SPEED, 1, 10, -1));
        for (int i = 0; i < 3; i++) {
            timeout();
            assertThat(f).isNotDone();
        }
        assertThat(link.sentOf(CommandLong.class)).extracting(CommandLong::confirmation).containsExactly(0, 1, 2, 3);
        timeout();
        assertThat(f).isCompletedWithValue(CommandResult.TIMEOUT);
        assertThat(link.sent).hasSize(4);
    }

    @Test
    void ordersAreQueuedOneInFlightAtATime() {
        var first = new CommandOrder("speed", CommandOrder.CMD_DO_CHANGE_SPEED, 1, 10, -1);
        var second = new CommandOrder("take-off", CommandOrder.CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 5);
        tracker.submit(first);
        tracker.submit(second);
        tracker.onPacket(heartbeat(CopterMode.GUIDED), link);
        assertThat(link.sent).hasSize(1);
        tracker.onPacket(ack(CommandOrder.CMD_DO_CHANGE_SPEED, MavResult.MAV_RESULT_ACCEPTED), link);
        assertThat(first.future).isCompletedWithValue(CommandResult.OK);
        assertThat(link.sentOf(CommandLong.class)).extracting(c -> c.command().value()).containsExactly(178, 22);
    }

    @Test
    void refusedArmingIsRetriedUntilItsWindowCloses() {
        var f = start(CommandOrder.retryingRefusals("arm", 400, Duration.ofSeconds(10), 1));
        for (int i = 0; i < 5; i++) { // more refusals than retries: they do not spend the budget
            tracker.onPacket(ack(400, MavResult.MAV_RESULT_TEMPORARILY_REJECTED), link);
            assertThat(f).isNotDone();
            timeout();
        }
        assertThat(link.sentOf(CommandLong.class)).hasSize(6);
        tracker.onPacket(ack(400, MavResult.MAV_RESULT_ACCEPTED), link);
        assertThat(f).isCompletedWithValue(CommandResult.OK);

        var late = start(CommandOrder.retryingRefusals("arm", 400, Duration.ofSeconds(2), 1));
        tracker.onPacket(ack(400, MavResult.MAV_RESULT_DENIED), link);
        timeout();
        tracker.onPacket(ack(400, MavResult.MAV_RESULT_DENIED), link); // 1.5 s: still inside the window
        assertThat(late).isNotDone();
        timeout();
        tracker.onPacket(ack(400, MavResult.MAV_RESULT_DENIED), link);
        assertThat(late).isCompletedWithValue(CommandResult.DENIED);
    }

    @Test
    void modeFallsBackToSetModeOnUnsupportedAndIsOkOnlyWhenTheHeartbeatShowsIt() {
        ModeOrder order = new ModeOrder(CopterMode.GUIDED);
        var f = start(order);
        CommandLong doSetMode = link.sentOf(CommandLong.class).get(0);
        assertThat(doSetMode.command().value()).isEqualTo(176);
        assertThat(doSetMode.param2()).isEqualTo(4f);

        tracker.onPacket(ack(176, MavResult.MAV_RESULT_UNSUPPORTED), link);
        SetMode setMode = (SetMode) link.last();
        assertThat(setMode.customMode()).isEqualTo(4);
        assertThat(setMode.baseMode().value()).isEqualTo(1);
        assertThat(order.usesSetMode()).isTrue();

        tracker.onPacket(ack(11, MavResult.MAV_RESULT_ACCEPTED), link);
        tracker.onPacket(heartbeat(CopterMode.STABILIZE), link);
        assertThat(f).isNotDone();
        tracker.onPacket(heartbeat(CopterMode.GUIDED), link);
        assertThat(f).isCompletedWithValue(CommandResult.OK);
    }

    @Test
    void theSetModeFallbackIsLearntOncePerDrone() {
        var first = start(new ModeOrder(CopterMode.GUIDED));
        tracker.onPacket(ack(176, MavResult.MAV_RESULT_UNSUPPORTED), link);
        tracker.onPacket(heartbeat(CopterMode.GUIDED), link);
        assertThat(first).isCompletedWithValue(CommandResult.OK);
        int probes = link.sentOf(CommandLong.class).size();

        // the next mode change goes straight to SET_MODE: no DO_SET_MODE round trip
        var second = start(new ModeOrder(CopterMode.LOITER));
        assertThat(link.last()).isInstanceOf(SetMode.class);
        assertThat(link.sentOf(CommandLong.class)).hasSize(probes);
        tracker.onPacket(heartbeat(CopterMode.LOITER), link);
        assertThat(second).isCompletedWithValue(CommandResult.OK);
    }

    @Test
    void acceptedDoSetModeStillWaitsForTheHeartbeat() {
        var f = start(new ModeOrder(CopterMode.AUTO));
        tracker.onPacket(ack(176, MavResult.MAV_RESULT_ACCEPTED), link);
        assertThat(f).isNotDone();
        tracker.onPacket(heartbeat(CopterMode.AUTO), link);
        assertThat(f).isCompletedWithValue(CommandResult.OK);
        assertThat(link.sentOf(SetMode.class)).isEmpty();
    }

    @Test
    void unansweredDoSetModeFallsBackToSetModeAndAModeThatNeverShowsTimesOut() {
        var f = start(new ModeOrder(CopterMode.LOITER));
        timeout();
        assertThat(link.last()).isInstanceOf(SetMode.class);
        for (int i = 0; i < 3; i++) {
            tracker.onPacket(heartbeat(CopterMode.STABILIZE), link);
            timeout();
        }
        assertThat(f).isCompletedWithValue(CommandResult.TIMEOUT);
    }

    @Test
    void uploadAnswersEachRequestInItsOwnFormAndSurvivesRepeatsAndLosses() {
        MissionUploadOrder order = new MissionUploadOrder(MISSION);
        var f = start(order);
        assertThat(((MissionCount) link.last()).count()).isEqualTo(4);

        timeout(); // MISSION_COUNT lost: sent again
        assertThat(link.sentOf(MissionCount.class)).hasSize(2);

        tracker.onPacket(MissionRequest.builder().seq(0).build(), link);
        assertThat(((io.dronefleet.mavlink.common.MissionItem) link.last()).seq()).isEqualTo(0);
        assertThat(link.missionInt).isFalse();
        tracker.onPacket(MissionRequestInt.builder().seq(1).build(), link);
        MissionItemInt item1 = (MissionItemInt) link.last();
        assertThat(item1.seq()).isEqualTo(1);
        assertThat(item1.x()).isEqualTo(394810000);
        assertThat(item1.y()).isEqualTo(-3490000);
        assertThat(item1.z()).isEqualTo(20f);
        tracker.onPacket(MissionRequestInt.builder().seq(1).build(), link); // item 1 was lost: asked again
        assertThat(((MissionItemInt) link.last()).seq()).isEqualTo(1);
        tracker.onPacket(MissionRequestInt.builder().seq(2).build(), link);
        for (int i = 0; i < 3; i++) {
            timeout(); // a silence mid-transfer: COUNT again restarts it
        }
        assertThat(f).isNotDone();
        tracker.onPacket(MissionRequestInt.builder().seq(2).build(), link); // progress renews the retries
        tracker.onPacket(MissionAck.builder().type(MavMissionResult.MAV_MISSION_ACCEPTED).build(), link);
        assertThat(f).isNotDone(); // item 3 never went out: an old ack
        tracker.onPacket(MissionRequestInt.builder().seq(3).build(), link);
        assertThat(((MissionItemInt) link.last()).command().value()).isEqualTo(MissionItem.CMD_NAV_LAND);
        tracker.onPacket(MissionAck.builder().type(MavMissionResult.MAV_MISSION_ACCEPTED).build(), link);
        assertThat(f).isCompletedWithValue(CommandResult.OK);
    }

    @Test
    void uploadRefusedByTheDroneFails() {
        var f = start(new MissionUploadOrder(MISSION));
        tracker.onPacket(MissionAck.builder().type(MavMissionResult.MAV_MISSION_NO_SPACE).build(), link);
        assertThat(f).isCompletedWithValue(CommandResult.FAILED);
    }

    @Test
    void downloadReadsEveryItemAndAcks() {
        link.missionInt = false;
        var f = start(new MissionDownloadOrder());
        assertThat(link.last()).isInstanceOf(MissionRequestList.class);
        tracker.onPacket(MissionCount.builder().count(2).build(), link);
        assertThat(((MissionRequest) link.last()).seq()).isEqualTo(0);
        timeout(); // no answer to MISSION_REQUEST: ask in the other form
        assertThat(((MissionRequestInt) link.last()).seq()).isEqualTo(0);
        var link0 = new FakeLink(clock);
        tracker.onPacket(MissionMessages.toItemInt(MISSION.get(0), 0, 0, link0), link);
        tracker.onPacket(MissionMessages.toItem(MISSION.get(1), 1, 0, link0), link);
        assertThat(link.last()).isInstanceOf(MissionAck.class);
        MissionDownload d = f.join();
        assertThat(d.result()).isEqualTo(CommandResult.OK);
        assertThat(d.items()).hasSize(2);
        assertThat(MissionMessages.sameItem(MISSION.get(1), d.items().get(1))).isTrue();
    }

    @Test
    void failAllCompletesEveryPendingOrder() {
        var inFlight = start(new CommandOrder("speed", CommandOrder.CMD_DO_CHANGE_SPEED, 1, 10, -1));
        MissionDownloadOrder queued = new MissionDownloadOrder();
        tracker.submit(queued);
        tracker.failAll(CommandResult.LINK_LOST);
        assertThat(inFlight).isCompletedWithValue(CommandResult.LINK_LOST);
        assertThat(queued.future.join().result()).isEqualTo(CommandResult.LINK_LOST);
    }

    @Test
    void atAHighSpeedUpAnOrderWaitsAtLeastTheWallTimeFloorBeforeItIsSentAgain() {
        ManualClock fast = new ManualClock();
        org.collisionsim.clock.SimClock twentyTimes = new org.collisionsim.clock.SimClock() {
            public long nanos() { return fast.nanos(); }
            public double speedup() { return 20; }
            public void sleep(Duration d) { fast.advance(d); }
        };
        FakeLink fastLink = new FakeLink(fast);
        CommandTracker t = new CommandTracker(twentyTimes, Duration.ofMillis(1500), 3);
        t.submit(new CommandOrder("take-off", CommandOrder.CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 20));
        t.onPacket(heartbeat(CopterMode.GUIDED), fastLink);
        assertThat(fastLink.sentOf(CommandLong.class)).hasSize(1);

        fast.advanceMillis(1501);           // the simulated timeout, but only 75 ms of wall time
        t.tick(fastLink);
        assertThat(fastLink.sentOf(CommandLong.class)).hasSize(1);

        fast.advanceMillis(8000 - 1501 + 1); // 0.4 s of wall time at 20x
        t.tick(fastLink);
        assertThat(fastLink.sentOf(CommandLong.class)).hasSize(2);
    }
}
