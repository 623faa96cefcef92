package org.collisionsim.mavlink;

import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import io.dronefleet.mavlink.common.MissionRequestList;
import java.util.ArrayList;
import java.util.List;
import org.collisionsim.mission.MissionItem;

/**
 * Mission download (SPEC §5): MISSION_REQUEST_LIST → MISSION_COUNT → request each item → MISSION_ACK. Items are
 * requested the way the drone asked for them last (MISSION_REQUEST_INT when unknown); an unanswered request is
 * re-sent in the other form, for firmware that knows only one.
 */
final class MissionDownloadOrder extends Order<MissionDownload> {

    private final List<MissionItem> items = new ArrayList<>();
    private int count = -1;
    private Boolean requestInt;

    @Override
    String name() {
        return "mission download";
    }

    @Override
    void send(DroneLink link) {
        if (requestInt == null) {
            requestInt = link.missionIntPreferred();
        }
        if (count < 0) {
            link.send(MissionRequestList.builder()
                    .targetSystem(link.targetSystem())
                    .targetComponent(link.targetComponent())
                    .build());
        } else if (requestInt) {
            link.send(MissionRequestInt.builder()
                    .targetSystem(link.targetSystem())
                    .targetComponent(link.targetComponent())
                    .seq(items.size())
                    .build());
        } else {
            link.send(MissionRequest.builder()
                    .targetSystem(link.targetSystem())
                    .targetComponent(link.targetComponent())
                    .seq(items.size())
                    .build());
        }
    }

    @Override
    void retransmit(DroneLink link) {
        if (count >= 0) {
            requestInt = !requestInt;
        }
        send(link);
    }

    @Override
    Reaction onMessage(Object payload, DroneLink link) {
        if (payload instanceof MissionCount c) {
            if (count >= 0 && !items.isEmpty()) {
                return Reaction.IGNORED; // a late answer to a re-sent list request
            }
            count = c.count();
            return next(link);
        }
        int seq = MissionMessages.seqOf(payload);
        if (seq >= 0 && count >= 0 && seq == items.size()) {
            items.add(MissionMessages.fromMessage(payload));
            return next(link);
        }
        if (payload instanceof MissionAck ack && count >= 0) {
            CommandResult result = MavResults.fromMissionResult(ack.type().value());
            return result.ok() ? Reaction.IGNORED : done(new MissionDownload(result, List.of()));
        }
        return Reaction.IGNORED;
    }

    private Reaction next(DroneLink link) {
        if (items.size() < count) {
            send(link);
            return Reaction.PROGRESS;
        }
        link.send(MissionAck.builder()
                .targetSystem(link.targetSystem())
                .targetComponent(link.targetComponent())
                .type(MavMissionResult.MAV_MISSION_ACCEPTED)
                .build());
        return done(new MissionDownload(CommandResult.OK, items));
    }

    @Override
    MissionDownload failure(CommandResult result) {
        return new MissionDownload(result, List.of());
    }
}
