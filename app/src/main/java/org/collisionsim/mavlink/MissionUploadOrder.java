package org.collisionsim.mavlink;

import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import java.util.List;
import org.collisionsim.mission.MissionItem;

/**
 * Mission upload (SPEC §5): MISSION_COUNT, then each MISSION_REQUEST is answered with MISSION_ITEM and each
 * MISSION_REQUEST_INT with MISSION_ITEM_INT (a repeated request gets the item again); done at MISSION_ACK.
 * On a timeout MISSION_COUNT is sent again, which restarts the drone's side of the transfer.
 */
final class MissionUploadOrder extends Order<CommandResult> {

    private final List<MissionItem> items;
    private boolean lastItemSent;

    /** @param items seq 0 (home) first */
    MissionUploadOrder(List<MissionItem> items) {
        if (items.isEmpty()) {
            throw new IllegalArgumentException("a mission needs at least the home item");
        }
        this.items = List.copyOf(items);
    }

    @Override
    String name() {
        return "mission upload (" + items.size() + " items)";
    }

    @Override
    void send(DroneLink link) {
        link.send(MissionCount.builder()
                .targetSystem(link.targetSystem())
                .targetComponent(link.targetComponent())
                .count(items.size())
                .build());
    }

    @Override
    Reaction onMessage(Object payload, DroneLink link) {
        if (payload instanceof MissionRequest r) {
            return answer(r.seq(), false, link);
        }
        if (payload instanceof MissionRequestInt r) {
            return answer(r.seq(), true, link);
        }
        if (payload instanceof MissionAck ack) {
            CommandResult result = MavResults.fromMissionResult(ack.type().value());
            // an early "accepted" belongs to an older exchange; an error ends this one
            return result.ok() && !lastItemSent ? Reaction.IGNORED : done(result);
        }
        return Reaction.IGNORED;
    }

    private Reaction answer(int seq, boolean asInt, DroneLink link) {
        if (seq < 0 || seq >= items.size()) {
            return Reaction.IGNORED;
        }
        link.missionIntPreferred(asInt);
        MissionItem item = items.get(seq);
        link.send(asInt ? MissionMessages.toItemInt(item, seq, 0, link) : MissionMessages.toItem(item, seq, 0, link));
        lastItemSent |= seq == items.size() - 1;
        return Reaction.PROGRESS;
    }

    @Override
    CommandResult failure(CommandResult result) {
        return result;
    }
}
