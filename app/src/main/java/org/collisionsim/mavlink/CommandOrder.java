package org.collisionsim.mavlink;

import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.util.EnumValue;
import java.time.Duration;
import java.util.Arrays;

/**
 * A COMMAND_LONG answered by COMMAND_ACK. With a refusal window, a refused command (pre-arm checks not passed
 * yet) is sent again until the window closes, then reported as refused.
 */
final class CommandOrder extends Order<CommandResult> {

    static final int CMD_NAV_TAKEOFF = 22;
    static final int CMD_DO_SET_MODE = 176;
    static final int CMD_DO_CHANGE_SPEED = 178;
    static final int CMD_COMPONENT_ARM_DISARM = 400;

    private final String name;
    private final int command;
    private final float[] params;
    private final long refusalWindowNanos;
    private long refusalDeadlineNanos = -1;
    private int confirmation;

    /** @param params param1..param7 (missing ones are 0) */
    CommandOrder(String name, int command, float... params) {
        this(name, command, Duration.ZERO, params);
    }

    private CommandOrder(String name, int command, Duration refusalWindow, float... params) {
        this.name = name;
        this.command = command;
        this.params = Arrays.copyOf(params, 7);
        this.refusalWindowNanos = refusalWindow.toNanos();
    }

    /** A command whose refusals (DENIED, TEMPORARILY_REJECTED) are retried until {@code refusalWindow} has passed. */
    static CommandOrder retryingRefusals(String name, int command, Duration refusalWindow, float... params) {
        return new CommandOrder(name, command, refusalWindow, params);
    }

    @Override
    String name() {
        return name;
    }

    /** Sent more than once: an earlier copy may have done the work, and its answer been lost. */
    boolean resent() {
        return confirmation > 1;
    }

    @Override
    void send(DroneLink link) {
        if (refusalDeadlineNanos < 0) {
            refusalDeadlineNanos = link.nanos() + refusalWindowNanos;
        }
        link.send(CommandLong.builder()
                .targetSystem(link.targetSystem())
                .targetComponent(link.targetComponent())
                .command(EnumValue.<MavCmd>create(command))
                .confirmation(Math.min(confirmation++, 255))
                .param1(params[0]).param2(params[1]).param3(params[2]).param4(params[3])
                .param5(params[4]).param6(params[5]).param7(params[6])
                .build());
    }

    @Override
    Reaction onMessage(Object payload, DroneLink link) {
        if (!(payload instanceof CommandAck ack) || ack.command().value() != command) {
            return Reaction.IGNORED;
        }
        int result = ack.result().value();
        if (result == MavResults.MAV_RESULT_IN_PROGRESS) {
            return Reaction.PROGRESS;
        }
        CommandResult translated = MavResults.fromMavResult(result);
        if (translated == CommandResult.DENIED && link.nanos() < refusalDeadlineNanos) {
            return Reaction.RESEND_LATER;
        }
        return done(translated);
    }

    @Override
    CommandResult failure(CommandResult result) {
        return result;
    }
}
