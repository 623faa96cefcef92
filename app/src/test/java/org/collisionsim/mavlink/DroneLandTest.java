package org.collisionsim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.common.GlobalPositionInt;
import java.util.concurrent.CompletableFuture;
import org.collisionsim.clock.ManualClock;
import org.junit.jupiter.api.Test;

/** LAND is final in {@link Drone}: nothing queued before it or asked after it may take the drone out of it. */
class DroneLandTest {

    private final ManualClock clock = new ManualClock();
    private final Drone drone = new Drone(1, clock, MavControllerConfig.defaults(), frame -> { }, false, w -> { });
    private final MavCodec vehicle = new MavCodec(1, 1, MavCodec.Version.V1);

    /** Any packet from the drone: the I/O thread then hands the requested orders to the tracker. */
    private void packet() {
        byte[] frame = vehicle.encode(GlobalPositionInt.builder().timeBootMs(1_000).lat(1).lon(1).build());
        drone.receive(frame, 0, frame.length);
    }

    @Test
    void aLoiterRequestedBeforeLandOrAnOrderAfterItIsRefused() {
        CompletableFuture<CommandResult> loiter = drone.action().setMode(CopterMode.LOITER);
        CompletableFuture<CommandResult> land = drone.action().land();
        CompletableFuture<CommandResult> resume = drone.action().setMode(CopterMode.AUTO);
        packet();
        assertThat(loiter).isCompletedWithValue(CommandResult.DENIED);
        assertThat(resume).isCompletedWithValue(CommandResult.DENIED);
        assertThat(land).as("in flight, waiting for the drone's answer").isNotDone();
        assertThat(drone.action().land()).as("LAND again is still allowed").isNotDone();
    }

    @Test
    void ordersQueuedInTheTrackerBehindTheOneInFlightAreCancelledByLand() {
        CompletableFuture<CommandResult> inFlight = drone.action().setMode(CopterMode.LOITER);
        CompletableFuture<CommandResult> queued = drone.action().setMode(CopterMode.GUIDED);
        packet();
        assertThat(queued).isNotDone();
        CompletableFuture<CommandResult> land = drone.action().land();
        packet();
        assertThat(queued).isCompletedWithValue(CommandResult.DENIED);
        assertThat(inFlight).as("already sent: its answer decides it").isNotDone();
        assertThat(land).isNotDone();
    }
}
