package org.collisionsim.mavlink;

import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.MavMode;
import io.dronefleet.mavlink.common.SetMode;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.util.EnumValue;

/**
 * Mode change (SPEC §5): COMMAND_LONG DO_SET_MODE first (Copter 3.6+); on UNSUPPORTED (Copter 3.5) or no answer,
 * the SET_MODE message. Either way it is OK only once a HEARTBEAT shows the new custom mode.
 */
final class ModeOrder extends Order<CommandResult> {

    private static final int MODE_FLAG_CUSTOM_MODE_ENABLED = 1;
    /** ArduPilot acks SET_MODE with a COMMAND_ACK whose command is the message id. */
    private static final int MSG_ID_SET_MODE = 11;

    private final CopterMode mode;
    private final CommandOrder doSetMode;
    private boolean useSetMode;
    private boolean sentOnce;

    ModeOrder(CopterMode mode) {
        this.mode = mode;
        this.doSetMode = new CommandOrder("DO_SET_MODE", CommandOrder.CMD_DO_SET_MODE,
                MODE_FLAG_CUSTOM_MODE_ENABLED, mode.customMode());
    }

    @Override
    String name() {
        return "mode " + mode;
    }

    boolean isLand() {
        return mode == CopterMode.LAND;
    }

    /** Whether it has fallen back to the SET_MODE message. */
    boolean usesSetMode() {
        return useSetMode;
    }

    @Override
    void send(DroneLink link) {
        if (!sentOnce) {
            sentOnce = true;
            useSetMode = link.setModeMessagePreferred();
        }
        if (useSetMode) {
            link.send(SetMode.builder()
                    .targetSystem(link.targetSystem())
                    .baseMode(EnumValue.<MavMode>create(MODE_FLAG_CUSTOM_MODE_ENABLED))
                    .customMode(mode.customMode())
                    .build());
        } else {
            doSetMode.send(link);
        }
    }

    @Override
    void retransmit(DroneLink link) {
        useSetMode = true; // an unanswered DO_SET_MODE: firmware that does not know it
        send(link);
    }

    @Override
    Reaction onMessage(Object payload, DroneLink link) {
        if (payload instanceof Heartbeat hb && hb.autopilot().entry() != MavAutopilot.MAV_AUTOPILOT_INVALID) {
            return hb.customMode() == mode.customMode() ? done(CommandResult.OK) : Reaction.IGNORED;
        }
        if (!(payload instanceof CommandAck ack)) {
            return Reaction.IGNORED;
        }
        int command = ack.command().value();
        int result = ack.result().value();
        if (command == CommandOrder.CMD_DO_SET_MODE && !useSetMode) {
            if (result == MavResults.MAV_RESULT_UNSUPPORTED) {
                useSetMode = true;
                link.setModeMessagePreferred(true);
                send(link);
                return Reaction.PROGRESS;
            }
        } else if (command != MSG_ID_SET_MODE) {
            return Reaction.IGNORED;
        }
        if (result == MavResults.MAV_RESULT_ACCEPTED || result == MavResults.MAV_RESULT_IN_PROGRESS) {
            return Reaction.PROGRESS; // accepted: the heartbeat will confirm it
        }
        return done(MavResults.fromMavResult(result));
    }

    @Override
    CommandResult failure(CommandResult result) {
        return result;
    }
}
