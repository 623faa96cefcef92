package org.collisionsim.mavlink;

import java.util.function.Function;

/**
 * A message answered by another message (PARAM_SET → PARAM_VALUE, MISSION_SET_CURRENT → MISSION_CURRENT,
 * MISSION_CLEAR_ALL → MISSION_ACK, ...), or not answered at all (RC_CHANNELS_OVERRIDE).
 */
final class ReplyOrder extends Order<CommandResult> {

    private final String name;
    private final Function<DroneLink, Object> request;
    private final Function<Object, CommandResult> reply;

    /** @param reply the result a message means for this order, or null when the message is not the answer */
    ReplyOrder(String name, Function<DroneLink, Object> request, Function<Object, CommandResult> reply) {
        this.name = name;
        this.request = request;
        this.reply = reply;
    }

    /** A message nobody answers: done once sent. */
    static ReplyOrder unanswered(String name, Function<DroneLink, Object> request) {
        return new ReplyOrder(name, request, null);
    }

    @Override
    String name() {
        return name;
    }

    @Override
    void send(DroneLink link) {
        link.send(request.apply(link));
        if (reply == null) {
            future.complete(CommandResult.OK);
        }
    }

    @Override
    Reaction onMessage(Object payload, DroneLink link) {
        CommandResult result = reply.apply(payload);
        return result == null ? Reaction.IGNORED : done(result);
    }

    @Override
    CommandResult failure(CommandResult result) {
        return result;
    }
}
