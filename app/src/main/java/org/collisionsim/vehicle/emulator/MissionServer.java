package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionClearAll;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import io.dronefleet.mavlink.common.MissionRequestList;
import io.dronefleet.mavlink.common.MissionSetCurrent;
import io.dronefleet.mavlink.util.EnumValue;
import java.util.ArrayList;
import java.util.List;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mission.MissionItem;

/**
 * The stored mission and its MISSION_* protocol (ArduPilot's AP_Mission with GCS_MAVLink's mission handling, 3.5
 * behaviour): item 0 is always home; an upload is pulled item by item with MISSION_REQUEST (MISSION_REQUEST_INT on
 * newer firmware), re-requested when an item does not come and abandoned when the sender goes quiet; downloads
 * answer each request kind with the matching item kind. It also keeps the current item, which the navigator moves
 * on as the mission is flown. Conversion from and to the MAVLink messages is the emulator's own, independent of the
 * controller's.
 */
final class MissionServer {

    /** What the rest of the copter does with the mission messages that are about flying, not storing. */
    interface Autopilot {

        /** MISSION_ITEM with current = 2 (a guided go-to): whether the mode took it (only GUIDED does). */
        boolean goTo(MissionItem item);

        /**
         * MISSION_SET_CURRENT to a valid item: whether the mission is being flown and restarted there (AUTO, the
         * mission not yet ended), in which case the navigator reports MISSION_CURRENT itself.
         */
        boolean restartAt(int seq, long nowNanos);
    }

    /** An upload item that does not come within this is asked for again. */
    static final long REQUEST_RETRY_NANOS = 1_500_000_000L;
    /** An upload without progress for this long is abandoned, as ArduPilot's mission timeout does. */
    static final long UPLOAD_GIVE_UP_NANOS = 8_000_000_000L;
    /** MISSION_ITEM.current value that makes a GUIDED copter fly to the item at once. */
    private static final int CURRENT_GUIDED_GO_TO = 2;
    private static final int FRAME_GLOBAL = 0;
    /** An upload's count when none is under way. */
    private static final int NO_UPLOAD = -1;

    private final int systemId;
    private final boolean requestsInt;
    private final GeoPoint home;
    private final Outbox outbox;
    private List<MissionItem> items = new ArrayList<>();
    private int currentSeq;
    private int peerSystemId;
    private int peerComponentId;
    private int uploadCount = NO_UPLOAD;
    private final List<MissionItem> uploadBuffer = new ArrayList<>();
    private long uploadRequestNanos;
    private long uploadProgressNanos;

    /**
     * @param systemId    the copter's MAVLink system id: messages for another system are ignored
     * @param requestsInt whether uploads are pulled with MISSION_REQUEST_INT (4.x) rather than MISSION_REQUEST (3.5)
     * @param home        item 0
     * @param peerSystemId    who requests go to until a message says otherwise
     * @param peerComponentId the same, component
     */
    MissionServer(int systemId, boolean requestsInt, GeoPoint home, Outbox outbox, int peerSystemId,
                  int peerComponentId) {
        this.systemId = systemId;
        this.requestsInt = requestsInt;
        this.home = home;
        this.outbox = outbox;
        this.peerSystemId = peerSystemId;
        this.peerComponentId = peerComponentId;
        items.add(homeItem());
    }

    /** Number of items, home included. */
    int size() {
        return items.size();
    }

    MissionItem item(int seq) {
        return items.get(seq);
    }

    int currentSeq() {
        return currentSeq;
    }

    void setCurrentSeq(int seq) {
        currentSeq = seq;
    }

    void sendCurrent() {
        outbox.send(MissionCurrent.builder().seq(currentSeq).build());
    }

    /** The sender of the message being handled: the requests and acks the copter starts are addressed to it. */
    void setPeer(int senderSystemId, int senderComponentId) {
        peerSystemId = senderSystemId;
        peerComponentId = senderComponentId;
    }

    /** Re-requests or abandons an upload that has stalled. */
    void tick(long nowNanos) {
        if (uploadCount == NO_UPLOAD) {
            return;
        }
        if (nowNanos - uploadProgressNanos >= UPLOAD_GIVE_UP_NANOS) {
            uploadCount = NO_UPLOAD;
            uploadBuffer.clear();
        } else if (nowNanos - uploadRequestNanos >= REQUEST_RETRY_NANOS) {
            requestUploadItem(nowNanos);
        }
    }

    /**
     * Reacts to one mission message addressed to this copter; other messages (HEARTBEAT, MISSION_ACK from the
     * ground station, anything unknown) need no answer and are ignored, as SITL does.
     */
    void handle(Object payload, long nowNanos, Autopilot autopilot) {
        if (payload instanceof io.dronefleet.mavlink.common.MissionItem m) {
            if (forMe(m.targetSystem())) {
                onItem(m.seq(), m.current(), new MissionItem(m.command().value(), m.frame().value(), m.param1(),
                        m.param2(), m.param3(), m.param4(), m.x(), m.y(), m.z(), m.autocontinue() != 0), nowNanos,
                        autopilot);
            }
        } else if (payload instanceof MissionItemInt m) {
            if (forMe(m.targetSystem())) {
                onItem(m.seq(), m.current(), new MissionItem(m.command().value(), m.frame().value(), m.param1(),
                        m.param2(), m.param3(), m.param4(), m.x() / 1e7, m.y() / 1e7, m.z(), m.autocontinue() != 0),
                        nowNanos, autopilot);
            }
        } else if (payload instanceof MissionCount c) {
            if (forMe(c.targetSystem())) {
                onCount(c.count(), nowNanos);
            }
        } else if (payload instanceof MissionClearAll c) {
            if (forMe(c.targetSystem())) {
                clear();
            }
        } else if (payload instanceof MissionRequestList r) {
            if (forMe(r.targetSystem())) {
                outbox.send(MissionCount.builder().count(items.size()).build());
            }
        } else if (payload instanceof MissionRequest r) {
            if (forMe(r.targetSystem())) {
                sendItem(r.seq(), false);
            }
        } else if (payload instanceof MissionRequestInt r) {
            if (forMe(r.targetSystem())) {
                sendItem(r.seq(), true);
            }
        } else if (payload instanceof MissionSetCurrent s) {
            if (forMe(s.targetSystem())) {
                onSetCurrent(s.seq(), nowNanos, autopilot);
            }
        }
    }

    private boolean forMe(int targetSystem) {
        return targetSystem == 0 || targetSystem == systemId;
    }

    /** MISSION_CLEAR_ALL, or an upload of no items: only home is left. */
    private void clear() {
        items = new ArrayList<>(List.of(homeItem()));
        currentSeq = 0;
        uploadCount = NO_UPLOAD;
        ack(MavMissionResult.MAV_MISSION_ACCEPTED);
    }

    private void onCount(int count, long nowNanos) {
        if (count <= 0) {
            clear();
            return;
        }
        uploadCount = count;
        uploadBuffer.clear();
        uploadProgressNanos = nowNanos;
        requestUploadItem(nowNanos);
    }

    private void onItem(int seq, int current, MissionItem item, long nowNanos, Autopilot autopilot) {
        if (current == CURRENT_GUIDED_GO_TO) {
            ack(autopilot.goTo(item) ? MavMissionResult.MAV_MISSION_ACCEPTED : MavMissionResult.MAV_MISSION_ERROR);
            return;
        }
        if (uploadCount == NO_UPLOAD) {
            ack(MavMissionResult.MAV_MISSION_ERROR);
            return;
        }
        if (seq == uploadBuffer.size()) {
            // ArduPilot keeps its own home as item 0, whatever the upload says
            uploadBuffer.add(seq == 0 ? homeItem() : item);
            uploadProgressNanos = nowNanos;
            if (uploadBuffer.size() == uploadCount) {
                items = new ArrayList<>(uploadBuffer);
                uploadBuffer.clear();
                uploadCount = NO_UPLOAD;
                if (currentSeq >= items.size()) {
                    currentSeq = 0;
                }
                ack(MavMissionResult.MAV_MISSION_ACCEPTED);
            } else {
                requestUploadItem(nowNanos);
            }
        } else if (seq < uploadBuffer.size()) {
            // a repeat of an item already stored: the sender missed our request, so ask again
            requestUploadItem(nowNanos);
        } else {
            ack(MavMissionResult.MAV_MISSION_INVALID_SEQUENCE);
        }
    }

    private void requestUploadItem(long nowNanos) {
        int seq = uploadBuffer.size();
        outbox.send(requestsInt
                ? MissionRequestInt.builder().targetSystem(peerSystemId).targetComponent(peerComponentId).seq(seq)
                        .build()
                : MissionRequest.builder().targetSystem(peerSystemId).targetComponent(peerComponentId).seq(seq)
                        .build());
        uploadRequestNanos = nowNanos;
    }

    private void sendItem(int seq, boolean asInt) {
        if (seq < 0 || seq >= items.size()) {
            ack(MavMissionResult.MAV_MISSION_INVALID_SEQUENCE);
            return;
        }
        MissionItem it = items.get(seq);
        int current = seq == currentSeq ? 1 : 0;
        int autocontinue = it.autocontinue() ? 1 : 0;
        // frame and command go out as numbers: the stored item may carry values the MAVLink library has no name for
        outbox.send(asInt
                ? MissionItemInt.builder().targetSystem(peerSystemId).targetComponent(peerComponentId).seq(seq)
                        .frame(EnumValue.create(it.frame())).command(EnumValue.create(it.command())).current(current)
                        .autocontinue(autocontinue).param1(it.param1()).param2(it.param2()).param3(it.param3())
                        .param4(it.param4()).x((int) Math.round(it.latDeg() * 1e7))
                        .y((int) Math.round(it.lonDeg() * 1e7)).z((float) it.altM()).build()
                : io.dronefleet.mavlink.common.MissionItem.builder().targetSystem(peerSystemId)
                        .targetComponent(peerComponentId).seq(seq).frame(EnumValue.create(it.frame()))
                        .command(EnumValue.create(it.command())).current(current).autocontinue(autocontinue)
                        .param1(it.param1()).param2(it.param2()).param3(it.param3()).param4(it.param4())
                        .x((float) it.latDeg()).y((float) it.lonDeg()).z((float) it.altM()).build());
    }

    private void onSetCurrent(int seq, long nowNanos, Autopilot autopilot) {
        if (seq >= 0 && seq < items.size()) {
            currentSeq = seq;
            if (autopilot.restartAt(seq, nowNanos)) {
                return;
            }
        }
        sendCurrent();
    }

    private void ack(MavMissionResult result) {
        outbox.send(MissionAck.builder().targetSystem(peerSystemId).targetComponent(peerComponentId).type(result)
                .build());
    }

    private MissionItem homeItem() {
        return new MissionItem(MavCmdId.NAV_WAYPOINT, FRAME_GLOBAL, 0, 0, 0, 0, home.latDeg(), home.lonDeg(),
                home.altM(), true);
    }
}
