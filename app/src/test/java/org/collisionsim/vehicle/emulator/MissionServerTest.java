package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavFrame;
import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import io.dronefleet.mavlink.common.MissionSetCurrent;
import java.util.ArrayList;
import java.util.List;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mission.MissionItem;
import org.junit.jupiter.api.Test;

/** The MISSION_* exchange of {@link MissionServer} alone, with a recording autopilot behind it. */
class MissionServerTest {

    private static final GeoPoint HOME = new GeoPoint(39.48, -0.35, 10);
    private static final long S = 1_000_000_000L;

    /** What the server asked of the autopilot, and whether it takes guided go-tos and restarts. */
    private static final class RecordingAutopilot implements MissionServer.Autopilot {
        final List<MissionItem> goTos = new ArrayList<>();
        final List<Integer> restarts = new ArrayList<>();
        boolean guided;
        boolean flyingMission;

        @Override
        public boolean goTo(MissionItem item) {
            goTos.add(item);
            return guided;
        }

        @Override
        public boolean restartAt(int seq, long nowNanos) {
            restarts.add(seq);
            return flyingMission;
        }
    }

    private final Outbox outbox = new Outbox();
    private final MissionServer server = new MissionServer(7, false, HOME, outbox, 255, 190);
    private final RecordingAutopilot autopilot = new RecordingAutopilot();

    private List<Object> send(Object payload, long nowNanos) {
        server.handle(payload, nowNanos, autopilot);
        return outbox.drain();
    }

    private static io.dronefleet.mavlink.common.MissionItem item(int seq, double lat, double lon, double alt) {
        return io.dronefleet.mavlink.common.MissionItem.builder().targetSystem(7).targetComponent(1).seq(seq)
                .frame(MavFrame.MAV_FRAME_GLOBAL_RELATIVE_ALT).command(MavCmd.MAV_CMD_NAV_WAYPOINT).autocontinue(1)
                .x((float) lat).y((float) lon).z((float) alt).build();
    }

    /** Uploads home and two waypoints north of it. */
    private void uploadThreeItems() {
        send(count(3), 0);
        send(item(0, 0, 0, 0), 0);
        send(item(1, 39.49, -0.34, 20), 0);
        assertThat(ackOf(send(item(2, 39.50, -0.34, 20), 0))).isEqualTo(MavMissionResult.MAV_MISSION_ACCEPTED);
    }

    private static MissionCount count(int n) {
        return MissionCount.builder().targetSystem(7).targetComponent(1).count(n).build();
    }

    private static MavMissionResult ackOf(List<Object> out) {
        assertThat(out).hasSize(1).first().isInstanceOf(MissionAck.class);
        return ((MissionAck) out.get(0)).type().entry();
    }

    private static int requestedSeq(List<Object> out) {
        assertThat(out).hasSize(1).first().isInstanceOf(MissionRequest.class);
        return ((MissionRequest) out.get(0)).seq();
    }

    @Test
    void uploadKeepsItsOwnHomeAsItemZeroAndAnswersTheSender() {
        server.setPeer(42, 43);
        List<Object> first = send(count(2), 0);
        assertThat(first).singleElement().isInstanceOfSatisfying(MissionRequest.class, r -> {
            assertThat(r.targetSystem()).isEqualTo(42);
            assertThat(r.targetComponent()).isEqualTo(43);
        });
        assertThat(requestedSeq(send(item(0, 1, 2, 3), 0))).isEqualTo(1);
        assertThat(ackOf(send(item(1, 39.49, -0.34, 20), 0))).isEqualTo(MavMissionResult.MAV_MISSION_ACCEPTED);
        assertThat(server.size()).isEqualTo(2);
        assertThat(server.item(0).latDeg()).isEqualTo(HOME.latDeg());
        assertThat(server.item(0).altM()).isEqualTo(HOME.altM());
        assertThat(server.item(1).latDeg()).isEqualTo((float) 39.49);
        assertThat(server.item(1).frame()).isEqualTo(3);
    }

    @Test
    void aRepeatedItemIsAskedForAgainAndASkippedOneIsAnInvalidSequence() {
        send(count(3), 0);
        send(item(0, 0, 0, 0), 0);
        assertThat(requestedSeq(send(item(0, 0, 0, 0), 0))).as("repeat of seq 0").isEqualTo(1);
        assertThat(ackOf(send(item(2, 39.49, -0.34, 20), 0))).isEqualTo(MavMissionResult.MAV_MISSION_INVALID_SEQUENCE);
        assertThat(server.size()).as("nothing stored yet").isEqualTo(1);
    }

    @Test
    void aStalledUploadIsAskedForAgainThenAbandoned() {
        send(count(3), 0);
        server.tick(S);
        assertThat(outbox.drain()).isEmpty();
        server.tick(3 * S / 2);
        assertThat(requestedSeq(outbox.drain())).isZero();
        for (long t = 2 * S; t < 8 * S; t += S / 10) {
            server.tick(t);
        }
        assertThat(outbox.drain()).hasSize(4).allSatisfy(m -> assertThat(m).isInstanceOf(MissionRequest.class));
        server.tick(8 * S);
        server.tick(20 * S);
        assertThat(outbox.drain()).as("abandoned after 8 s without progress").isEmpty();
        assertThat(ackOf(send(item(0, 0, 0, 0), 20 * S))).isEqualTo(MavMissionResult.MAV_MISSION_ERROR);
    }

    @Test
    void anItemWithoutAnUploadIsAnErrorAndAGuidedGoToGoesToTheVehicle() {
        assertThat(ackOf(send(item(1, 39.49, -0.34, 20), 0))).isEqualTo(MavMissionResult.MAV_MISSION_ERROR);
        assertThat(autopilot.goTos).isEmpty();

        io.dronefleet.mavlink.common.MissionItem goTo = io.dronefleet.mavlink.common.MissionItem.builder()
                .targetSystem(7).frame(MavFrame.MAV_FRAME_GLOBAL_RELATIVE_ALT).command(MavCmd.MAV_CMD_NAV_WAYPOINT)
                .current(2).x(39.49f).y(-0.34f).z(15).build();
        assertThat(ackOf(send(goTo, 0))).as("not in GUIDED").isEqualTo(MavMissionResult.MAV_MISSION_ERROR);
        autopilot.guided = true;
        assertThat(ackOf(send(goTo, 0))).isEqualTo(MavMissionResult.MAV_MISSION_ACCEPTED);
        assertThat(autopilot.goTos).hasSize(2).last().satisfies(i -> assertThat(i.altM()).isEqualTo(15));
        assertThat(server.size()).as("a go-to is not stored").isEqualTo(1);
    }

    @Test
    void setCurrentIsReportedHereUnlessTheMissionIsFlownAndAnInvalidSeqKeepsTheCurrentOne() {
        uploadThreeItems();
        for (int seq : new int[] {2, 9}) {
            List<Object> out = send(MissionSetCurrent.builder().targetSystem(7).seq(seq).build(), 0);
            assertThat(out).as("set current %d", seq).singleElement()
                    .isInstanceOfSatisfying(MissionCurrent.class, c -> assertThat(c.seq()).isEqualTo(2));
        }
        autopilot.flyingMission = true;
        assertThat(send(MissionSetCurrent.builder().targetSystem(7).seq(1).build(), 0)).as("AUTO reports it").isEmpty();
        assertThat(autopilot.restarts).containsExactly(2, 1);
        assertThat(server.currentSeq()).isEqualTo(1);
    }

    @Test
    void aShorterMissionResetsTheCurrentItemAndDownloadsMarkIt() {
        uploadThreeItems();
        server.setCurrentSeq(2);
        send(count(2), 0);
        send(item(0, 0, 0, 0), 0);
        send(item(1, 39.49, -0.34, 20), 0);
        assertThat(server.currentSeq()).isZero();
        List<Object> out = send(MissionRequestInt.builder().targetSystem(7).seq(0).build(), 0);
        assertThat(out).singleElement().isInstanceOfSatisfying(MissionItemInt.class, i -> {
            assertThat(i.current()).isEqualTo(1);
            assertThat(i.x()).isEqualTo(394800000);
            assertThat(i.frame().value()).isZero();
        });
    }

    @Test
    void messagesForAnotherSystemAreIgnoredAndNewerFirmwareAsksWithRequestInt() {
        assertThat(send(MissionCount.builder().targetSystem(8).count(2).build(), 0)).isEmpty();
        MissionServer newer = new MissionServer(7, true, HOME, outbox, 255, 190);
        newer.handle(count(2), 0, autopilot);
        assertThat(outbox.drain()).singleElement().isInstanceOf(MissionRequestInt.class);
    }
}
