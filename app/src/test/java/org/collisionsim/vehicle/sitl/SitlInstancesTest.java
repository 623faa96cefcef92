package org.collisionsim.vehicle.sitl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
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
    void runsStartingAtOnceGetDistinctInstances() throws Exception {
        int runs = 8;
        ExecutorService pool = Executors.newFixedThreadPool(runs);
        CountDownLatch go = new CountDownLatch(1);
        List<Future<SitlInstances.Reservation>> futures = new ArrayList<>();
        try {
            for (int i = 0; i < runs; i++) {
                // each run has its own SitlInstances, as each run's backend does; the lock folder is shared
                SitlInstances run = new SitlInstances(lockDir, n -> true);
                futures.add(pool.submit(() -> {
                    go.await();
                    return run.reserve();
                }));
            }
            go.countDown();
            List<SitlInstances.Reservation> held = new ArrayList<>();
            for (Future<SitlInstances.Reservation> f : futures) {
                held.add(f.get(30, TimeUnit.SECONDS));
            }
            assertThat(held).extracting(SitlInstances.Reservation::instance).doesNotHaveDuplicates()
                    .containsExactlyInAnyOrder(0, 1, 2, 3, 4, 5, 6, 7);
            held.forEach(SitlInstances.Reservation::close);
        } finally {
            pool.shutdownNow();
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
