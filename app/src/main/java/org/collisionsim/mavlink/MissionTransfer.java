package org.collisionsim.mavlink;

import io.dronefleet.mavlink.common.MissionClearAll;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.function.Consumer;
import org.collisionsim.mission.MissionItem;

/**
 * One drone's mission on the vehicle: clear, upload and read back (with the vehicle's request retries and the
 * transfer begun again when it fails), and the run's set-up composite around it. Its orders share the drone's
 * {@link Action} queue, so that a LAND stops a transfer too.
 */
public final class MissionTransfer {

    /** Whole mission transfers (clear, upload, read-back) tried before the setup fails. */
    private static final int MISSION_TRANSFERS = 4;

    private final int id;
    private final Action action;
    private final Consumer<String> warnings;
    private int restarts;

    MissionTransfer(int id, Action action, Consumer<String> warnings) {
        this.id = id;
        this.action = action;
        this.warnings = warnings;
    }

    public CompletableFuture<CommandResult> clear() {
        return action.submit(new ReplyOrder("clear mission", l -> MissionClearAll.builder()
                .targetSystem(l.targetSystem())
                .targetComponent(l.targetComponent())
                .build(), Action::missionAck));
    }

    /** @param items seq 0 (home) first */
    public CompletableFuture<CommandResult> upload(List<MissionItem> items) {
        return action.submit(new MissionUploadOrder(items));
    }

    public CompletableFuture<MissionDownload> download() {
        return action.submit(new MissionDownloadOrder());
    }

    /** Mission transfers begun again so far. */
    long restarts() {
        return restarts;
    }

    /**
     * Setup: BATT_CAPACITY, clear, upload, then read back and compare (seq 0 is left out: the drone puts its own
     * home there).
     */
    public CompletableFuture<CommandResult> setup(List<MissionItem> upload, float battCapacityMah) {
        int lands = action.landOrders();
        return action.setParam("BATT_CAPACITY", battCapacityMah)
                .thenCompose(action.next(lands, () -> transfer(upload, MISSION_TRANSFERS)));
    }

    /**
     * Clear, upload and read back the mission; a transfer that fails (the vehicle gave up waiting for an item, an
     * item read back wrong) is begun again from the clear, as a ground station does, at most {@code attempts}
     * times in all.
     */
    private CompletableFuture<CommandResult> transfer(List<MissionItem> upload, int attempts) {
        int lands = action.landOrders();
        // the read-back decides: an upload whose last answer was lost may still have stored the whole mission
        return clear()
                .thenCompose(action.next(lands, () -> upload(upload)))
                .thenCompose(r -> r == CommandResult.LINK_LOST || action.landOrders() != lands ? Action.done(r)
                        : download().thenApply(d -> compare(upload, d)))
                .thenCompose(r -> {
                    if (r.ok() || attempts <= 1 || r == CommandResult.LINK_LOST || action.landOrders() != lands) {
                        return Action.done(r);
                    }
                    restarts++;
                    return transfer(upload, attempts - 1);
                });
    }

    private CommandResult compare(List<MissionItem> sent, MissionDownload read) {
        if (!read.result().ok()) {
            return read.result();
        }
        if (read.items().size() != sent.size()) {
            warnings.accept("drone " + id + " holds " + read.items().size() + " mission items, " + sent.size()
                    + " were sent");
            return CommandResult.FAILED;
        }
        for (int seq = 1; seq < sent.size(); seq++) {
            if (!MissionMessages.sameItem(sent.get(seq), read.items().get(seq))) {
                warnings.accept("drone " + id + " mission item " + seq + " reads back as " + read.items().get(seq)
                        + ", sent " + sent.get(seq));
                return CommandResult.FAILED;
            }
        }
        return CommandResult.OK;
    }
}
