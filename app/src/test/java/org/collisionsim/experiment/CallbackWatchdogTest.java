package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import org.collisionsim.mavlink.CommandResult;
import org.collisionsim.api.OrderOutcome;
import org.junit.jupiter.api.Test;

/** The watchdog over plug-in callbacks on the loop's thread: loops and blocks are caught, load alone never is. */
class CallbackWatchdogTest {

    private static final Duration LIMIT = Duration.ofMillis(400);
    private static final Duration NEVER = Duration.ofHours(1);

    @Test
    void aCallbackThatLoopsIsJudgedOnItsCpuTimeAndInterrupted() {
        try (CallbackWatchdog watchdog = new CallbackWatchdog(LIMIT, NEVER, NEVER)) {
            watchdog.enter("protocol p on drone 1, in timer");
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
            boolean interrupted = false;
            while (!interrupted && System.nanoTime() < deadline) {
                interrupted = Thread.currentThread().isInterrupted(); // a loop that at least looks
            }
            watchdog.exit();
            assertThat(interrupted).as("interrupted by the watchdog").isTrue();
            assertThat(watchdog.verdict()).startsWith("protocol p on drone 1, in timer ran for").endsWith("CPU time");
            assertThat(Thread.currentThread().isInterrupted()).as("the interrupt stays with the callback").isFalse();
        }
    }

    @Test
    void aCallbackThatBlocksIsJudgedOnTheTimeItWaits() {
        try (CallbackWatchdog watchdog = new CallbackWatchdog(NEVER, LIMIT, NEVER)) {
            watchdog.enter("protocol p on drone 2, in start");
            boolean interrupted = false;
            try {
                Thread.sleep(20_000);
            } catch (InterruptedException e) {
                interrupted = true;
            }
            watchdog.exit();
            assertThat(interrupted).isTrue();
            assertThat(watchdog.verdict()).startsWith("protocol p on drone 2, in start waited (timed_waiting) for");
        }
    }

    /** Eight threads compete for two cores: the callback takes far longer than its limit in wall time, not in CPU. */
    @Test
    void loadAloneNeverTriggersIt() throws Exception {
        AtomicBoolean stop = new AtomicBoolean();
        List<Thread> hogs = new ArrayList<>();
        for (int i = 0; i < 8; i++) {
            Thread t = new Thread(() -> {
                long x = 0;
                while (!stop.get()) {
                    x += System.nanoTime() & 1;
                }
                if (x == 42) {
                    System.out.print("");
                }
            });
            t.setDaemon(true);
            t.start();
            hogs.add(t);
        }
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        try (CallbackWatchdog watchdog = new CallbackWatchdog(LIMIT, LIMIT, NEVER)) {
            watchdog.enter("protocol p on drone 3, in timer");
            long cpu0 = mx.getCurrentThreadCpuTime();
            long wall0 = System.nanoTime();
            while (mx.getCurrentThreadCpuTime() - cpu0 < LIMIT.toNanos() / 2) {
                Math.sqrt(System.nanoTime()); // half the limit of CPU, however long that takes in wall time
            }
            long wallNanos = System.nanoTime() - wall0;
            watchdog.exit();
            assertThat(watchdog.verdict()).as("after %d ms of wall time", wallNanos / 1_000_000).isNull();
        } finally {
            stop.set(true);
            for (Thread t : hogs) {
                t.join();
            }
        }
    }

    @Test
    void ordersEndAsDoneRefusedOrTimedOut() {
        assertThat(PluginDrone.outcome(CommandResult.OK, null)).isEqualTo(OrderOutcome.DONE);
        assertThat(PluginDrone.outcome(CommandResult.DENIED, null).status()).isEqualTo(OrderOutcome.Status.REFUSED);
        assertThat(PluginDrone.outcome(CommandResult.UNSUPPORTED, null).status())
                .isEqualTo(OrderOutcome.Status.REFUSED);
        assertThat(PluginDrone.outcome(CommandResult.TIMEOUT, null).status())
                .isEqualTo(OrderOutcome.Status.TIMED_OUT);
        assertThat(PluginDrone.outcome(CommandResult.LINK_LOST, null).status())
                .isEqualTo(OrderOutcome.Status.TIMED_OUT);
        assertThat(PluginDrone.outcome(null, new java.util.concurrent.TimeoutException()).status())
                .isEqualTo(OrderOutcome.Status.TIMED_OUT);
        assertThat(PluginDrone.outcome(CommandResult.FAILED, null).toString()).isEqualTo("REFUSED (FAILED)");
    }
}
