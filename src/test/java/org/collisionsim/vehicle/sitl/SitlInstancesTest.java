package org.collisionsim.vehicle.sitl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.nio.file.Path;
import java.util.Set;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SitlInstancesTest {

    @TempDir
    Path lockDir;

    @Test
    void skipsBusyPortsAndReservedInstances() throws Exception {
        Set<Integer> busy = Set.of(0, 1, 3);
        SitlInstances instances = new SitlInstances(lockDir, n -> !busy.contains(n));
        SitlInstances otherRun = new SitlInstances(lockDir, n -> !busy.contains(n));
        try (SitlInstances.Reservation first = instances.reserve();
                SitlInstances.Reservation second = otherRun.reserve()) {
            assertThat(first.instance()).isEqualTo(2);
            assertThat(second.instance()).isEqualTo(4);
        }
        try (SitlInstances.Reservation again = instances.reserve()) {
            assertThat(again.instance()).as("released on close").isEqualTo(2);
        }
    }

    @Test
    void saysSoWhenEveryInstanceIsTaken() {
        SitlInstances instances = new SitlInstances(lockDir, n -> false);
        assertThatThrownBy(instances::reserve).isInstanceOf(IOException.class).hasMessageContaining("no free SITL");
    }

    @Test
    void aListeningMavlinkPortMakesTheInstanceBusy() throws Exception {
        SitlInstances instances = new SitlInstances(lockDir, SitlInstances::portsFree);
        int instance;
        try (SitlInstances.Reservation reservation = instances.reserve()) {
            instance = reservation.instance();
        }
        ServerSocket holder = new ServerSocket();
        try {
            holder.bind(new InetSocketAddress(SitlInstances.mavlinkPort(instance)));
        } catch (IOException takenMeanwhile) {
            holder.close();
            Assumptions.abort("port " + SitlInstances.mavlinkPort(instance) + " was taken by someone else");
        }
        try (holder; SitlInstances.Reservation reservation = instances.reserve()) {
            assertThat(SitlInstances.portsFree(instance)).isFalse();
            assertThat(reservation.instance()).isNotEqualTo(instance);
        }
    }

    @Test
    void mavlinkPortsStepByTen() {
        assertThat(SitlInstances.mavlinkPort(0)).isEqualTo(5760);
        assertThat(SitlInstances.mavlinkPort(SitlInstances.MAX_INSTANCE)).isEqualTo(8310);
    }
}
