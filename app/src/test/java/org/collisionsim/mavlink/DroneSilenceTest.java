package org.collisionsim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavType;
import org.collisionsim.clock.ManualClock;
import org.junit.jupiter.api.Test;

/**
 * A drone is lost after the link timeout without a frame. For a vehicle outside the JVM the run's clock alone
 * cannot tell: a host that stalls for a while and then catches up runs simulated seconds in a few milliseconds of
 * wall time, in which no vehicle could have answered. Its silence needs wall time too.
 */
class DroneSilenceTest {

    private final ManualClock clock = new ManualClock();
    private final MavCodec vehicle = new MavCodec(1, 1, MavCodec.Version.V1);

    private Drone online(boolean overSocket) {
        Drone d = new Drone(1, clock, MavControllerConfig.defaults(), frame -> { }, overSocket, w -> { });
        byte[] hb = vehicle.encode(Heartbeat.builder().type(MavType.MAV_TYPE_QUADROTOR)
                .autopilot(MavAutopilot.MAV_AUTOPILOT_ARDUPILOTMEGA).build());
        d.receive(hb, 0, hb.length);
        return d;
    }

    @Test
    void inTheJvmTheRunsClockAloneDecides() {
        Drone d = online(false);
        clock.advanceMillis(MavControllerConfig.defaults().linkTimeout().toMillis() + 1);
        assertThat(d.silent()).isTrue();
    }

    @Test
    void overASocketSimulatedSilenceWithoutWallTimeIsNoLostLink() {
        Drone d = online(true);
        clock.advanceMillis(MavControllerConfig.defaults().linkTimeout().toMillis() * 10); // a catch-up burst
        assertThat(d.silent()).as("no wall time has passed: the vehicle could not have answered").isFalse();
    }
}
