package org.collisionsim.mavlink;

import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavFrame;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.util.EnumValue;
import org.collisionsim.mission.MissionItem;

/** Conversions between {@link MissionItem} and MISSION_ITEM / MISSION_ITEM_INT, for both ends of a link. */
public final class MissionMessages {

    /** MISSION_ITEM.current value that makes a GUIDED drone fly to the item at once. */
    static final int CURRENT_GUIDED_GOTO = 2;

    private MissionMessages() {
    }

    /** MISSION_ITEM_INT when {@code asInt} (the answer to MISSION_REQUEST_INT), else MISSION_ITEM. */
    public static Object toMessage(MissionItem item, int seq, int current, int targetSystem, int targetComponent,
                                   boolean asInt) {
        return asInt ? toItemInt(item, seq, current, targetSystem, targetComponent)
                : toItem(item, seq, current, targetSystem, targetComponent);
    }

    static io.dronefleet.mavlink.common.MissionItem toItem(MissionItem item, int seq, int current, DroneLink link) {
        return toItem(item, seq, current, link.targetSystem(), link.targetComponent());
    }

    static MissionItemInt toItemInt(MissionItem item, int seq, int current, DroneLink link) {
        return toItemInt(item, seq, current, link.targetSystem(), link.targetComponent());
    }

    private static io.dronefleet.mavlink.common.MissionItem toItem(MissionItem item, int seq, int current,
                                                                   int targetSystem, int targetComponent) {
        return io.dronefleet.mavlink.common.MissionItem.builder()
                .targetSystem(targetSystem)
                .targetComponent(targetComponent)
                .seq(seq)
                .frame(EnumValue.<MavFrame>create(item.frame()))
                .command(EnumValue.<MavCmd>create(item.command()))
                .current(current)
                .autocontinue(item.autocontinue() ? 1 : 0)
                .param1(item.param1()).param2(item.param2()).param3(item.param3()).param4(item.param4())
                .x((float) item.latDeg()).y((float) item.lonDeg()).z((float) item.altM())
                .build();
    }

    private static MissionItemInt toItemInt(MissionItem item, int seq, int current, int targetSystem,
                                            int targetComponent) {
        return MissionItemInt.builder()
                .targetSystem(targetSystem)
                .targetComponent(targetComponent)
                .seq(seq)
                .frame(EnumValue.<MavFrame>create(item.frame()))
                .command(EnumValue.<MavCmd>create(item.command()))
                .current(current)
                .autocontinue(item.autocontinue() ? 1 : 0)
                .param1(item.param1()).param2(item.param2()).param3(item.param3()).param4(item.param4())
                .x((int) Math.round(item.latDeg() * 1e7)).y((int) Math.round(item.lonDeg() * 1e7))
                .z((float) item.altM())
                .build();
    }

    /** The sequence number of a MISSION_ITEM(_INT), or -1 for any other message. */
    public static int seqOf(Object payload) {
        if (payload instanceof io.dronefleet.mavlink.common.MissionItem m) {
            return m.seq();
        }
        if (payload instanceof MissionItemInt m) {
            return m.seq();
        }
        return -1;
    }

    /** The item a MISSION_ITEM(_INT) carries; call only when {@link #seqOf} is not -1. */
    public static MissionItem fromMessage(Object payload) {
        if (payload instanceof io.dronefleet.mavlink.common.MissionItem m) {
            return new MissionItem(m.command().value(), m.frame().value(), m.param1(), m.param2(), m.param3(),
                    m.param4(), m.x(), m.y(), m.z(), m.autocontinue() != 0);
        }
        MissionItemInt m = (MissionItemInt) payload;
        return new MissionItem(m.command().value(), m.frame().value(), m.param1(), m.param2(), m.param3(),
                m.param4(), m.x() / 1e7, m.y() / 1e7, m.z(), m.autocontinue() != 0);
    }

    /**
     * Whether a read-back item is the one uploaded: same command and frame, position within what a float
     * MISSION_ITEM keeps (about 1e-5 degrees at these magnitudes), altitude within 1 cm.
     */
    static boolean sameItem(MissionItem sent, MissionItem read) {
        return sent.command() == read.command() && sent.frame() == read.frame()
                && Math.abs(sent.latDeg() - read.latDeg()) < 1e-5 && Math.abs(sent.lonDeg() - read.lonDeg()) < 1e-5
                && Math.abs(sent.altM() - read.altM()) < 0.01;
    }
}
