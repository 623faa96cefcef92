package org.collisionsim.clock;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.ByteBuffer;
import java.nio.channels.DatagramChannel;
import java.nio.channels.SelectionKey;
import java.nio.channels.Selector;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ScheduledFuture;
import org.junit.jupiter.api.Test;

/** The run's one engine: the discrete-event schedule, on virtual time and paced to the wall clock. */
class EventLoopTest {

    private final EventLoop time = EventLoop.virtual();
    private final List<String> log = new ArrayList<>();
    private final List<String> failures = new ArrayList<>();

    {
        time.onFailure(failures::add);
    }

    private Runnable note(String what) {
        return () -> log.add(what + "@" + time.nanos() / 1_000_000);
    }

    @Test
    void eventsRunInTimeOrderAndAtEqualTimesInTheOrderTheyWereScheduled() {
        time.after(Duration.ofMillis(30), note("c"));
        time.after(Duration.ofMillis(10), note("a"));
        time.after(Duration.ofMillis(10), note("b"));
        time.execute(note("now"));

        time.sleep(Duration.ofMillis(50));

        assertThat(log).containsExactly("now@0", "a@10", "b@10", "c@30");
        assertThat(time.nanos()).isEqualTo(50_000_000L);
    }

    @Test
    void aPeriodicTaskRunsAtFixedRateUntilCancelled() {
        ScheduledFuture<?> f = time.every(Duration.ofMillis(5), Duration.ofMillis(20), note("tick"));
        time.sleep(Duration.ofMillis(50));
        f.cancel(false);
        time.sleep(Duration.ofMillis(100));

        assertThat(log).containsExactly("tick@5", "tick@25", "tick@45");
        assertThat(f.isCancelled()).isTrue();
        assertThat(time.pending()).isZero();
    }

    @Test
    void anEventScheduledByAnEventRunsInTheSameSleepWhenItIsDue() {
        time.after(Duration.ofMillis(10), () -> {
            log.add("first@" + time.nanos() / 1_000_000);
            time.after(Duration.ofMillis(5), note("second"));
            time.execute(note("same instant"));
        });
        time.sleep(Duration.ofMillis(20));

        assertThat(log).containsExactly("first@10", "same instant@10", "second@15");
    }

    @Test
    void idleRunsTenMillisecondsOrJumpsToTheNextEventOrStepsWhenThereAreNone() {
        time.after(Duration.ofMillis(1), note("soon"));
        time.after(Duration.ofMillis(9), note("within"));
        time.after(Duration.ofMillis(11), note("next quantum"));
        time.idle();
        assertThat(log).containsExactly("soon@1", "within@9");
        assertThat(time.nanos()).isEqualTo(10_000_000L);

        time.idle();
        time.after(Duration.ofSeconds(7), note("later"));
        time.idle();
        assertThat(log).containsExactly("soon@1", "within@9", "next quantum@11", "later@7020");
        assertThat(time.nanos()).isEqualTo(7_020_000_000L);

        time.idle();
        assertThat(time.nanos()).as("nothing scheduled: time still passes, so deadlines expire")
                .isEqualTo(7_120_000_000L);
    }

    @Test
    void aFailingTaskIsReportedAndDoesNotStopThePeriodicOnesOrTheOthers() {
        time.every(Duration.ofMillis(10), () -> {
            throw new IllegalStateException("boom");
        });
        time.every(Duration.ofMillis(10), note("ok"));
        time.sleep(Duration.ofMillis(25));

        assertThat(log).containsExactly("ok@0", "ok@10", "ok@20");
        assertThat(failures).hasSize(3).allMatch(f -> f.equals("an event failed: java.lang.IllegalStateException: boom"));
    }

    @Test
    void anEventMayNotWaitOnTheScheduleThatRunsIt() {
        time.execute(() -> time.sleep(Duration.ofMillis(1)));
        List<Throwable> seen = new ArrayList<>();
        time.execute(() -> {
            try {
                time.sleep(Duration.ofMillis(1));
            } catch (IllegalStateException e) {
                seen.add(e);
            }
        });
        time.sleep(Duration.ofMillis(1));
        assertThat(seen).singleElement().satisfies(e -> assertThat(e).hasMessageContaining("waited on the event loop"));
    }

    @Test
    void aTaskThatHasNotRunCannotBeWaitedFor() {
        ScheduledFuture<?> f = time.after(Duration.ofMillis(10), note("x"));
        assertThatThrownBy(f::get).isInstanceOf(IllegalStateException.class);
        time.sleep(Duration.ofMillis(10));
        assertThat(f.isDone()).isTrue();
    }

    /** The same schedule, paced at 4×: the same events in the same order, none before its wall deadline. */
    @Test
    void aPacedLoopRunsTheSameEventsNoEarlierThanTheirWallDeadlines() {
        List<String> paced = new ArrayList<>();
        List<Long> lateNanos = new ArrayList<>();
        try (EventLoop loop = EventLoop.paced(4)) {
            long wall0 = System.nanoTime();
            for (EventLoop l : List.of(time, loop)) {
                List<String> into = l == time ? log : paced;
                l.every(Duration.ofMillis(40), () -> into.add("tick@" + l.nanos() / 1_000_000));
                l.after(Duration.ofMillis(100), () -> {
                    into.add("once@" + l.nanos() / 1_000_000);
                    l.execute(() -> into.add("same instant@" + l.nanos() / 1_000_000));
                });
            }
            loop.every(Duration.ofMillis(40), () -> lateNanos.add(System.nanoTime() - wall0
                    - loop.nanos() / 4));
            time.sleep(Duration.ofMillis(200));
            loop.sleep(Duration.ofMillis(200));
            assertThat(System.nanoTime() - wall0).as("200 ms simulated at 4× take 50 ms of wall time")
                    .isGreaterThanOrEqualTo(50_000_000L);
            assertThat(loop.pacing().requestedSpeedup()).isEqualTo(4);
        }
        assertThat(paced).isEqualTo(log).contains("once@100", "same instant@100", "tick@200");
        assertThat(lateNanos).allMatch(n -> n >= 0, "no event before its deadline");
    }

    /** A host that falls behind delays events: nothing is skipped, the lag is measured, simulated time never jumps. */
    @Test
    void aLoopThatFallsBehindRunsEveryEventLateAndCatchesUp() {
        try (EventLoop loop = EventLoop.paced(10)) {
            loop.after(Duration.ofMillis(100), () -> {
                log.add("slow@" + loop.nanos() / 1_000_000);
                long until = System.nanoTime() + 300_000_000L; // a stalled host: 3 s simulated of wall time
                while (System.nanoTime() < until) {
                    Thread.onSpinWait();
                }
            });
            loop.every(Duration.ofMillis(500), Duration.ofMillis(500), () -> log.add("tick@" + loop.nanos() / 1_000_000));
            loop.sleep(Duration.ofMillis(2000));
            assertThat(log).containsExactly("slow@100", "tick@500", "tick@1000", "tick@1500", "tick@2000");
            assertThat(loop.pacing().maxLagWallS()).isGreaterThan(0.2);
        }
    }

    /**
     * A datagram that arrived while the loop was busy is handled before the next (overdue) event: a reply waiting in
     * a socket is never judged late because the host was slow.
     */
    @Test
    void inputThatArrivedBeforeAnOverdueEventIsHandledFirst() throws Exception {
        try (EventLoop loop = EventLoop.paced(1);
             DatagramChannel socket = DatagramChannel.open().bind(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0));
             DatagramChannel peer = DatagramChannel.open();
             Selector selector = Selector.open()) {
            socket.configureBlocking(false);
            socket.register(selector, SelectionKey.OP_READ);
            ByteBuffer buffer = ByteBuffer.allocate(64);
            loop.addIo(wait -> {
                int ready = wait <= 0 ? selector.selectNow() : selector.select(Math.max(1, wait / 1_000_000));
                selector.selectedKeys().clear();
                boolean any = false;
                while (ready > 0 && socket.receive(buffer.clear()) != null) {
                    log.add("datagram@" + loop.nanos() / 1_000_000);
                    any = true;
                }
                return any;
            });
            loop.after(Duration.ofMillis(10), () -> {
                log.add("busy@" + loop.nanos() / 1_000_000);
                try {
                    peer.send(ByteBuffer.wrap(new byte[] {1}), socket.getLocalAddress());
                } catch (java.io.IOException e) {
                    throw new java.io.UncheckedIOException(e);
                }
                long until = System.nanoTime() + 1_100_000_000L; // past the next event's deadline
                while (System.nanoTime() < until) {
                    Thread.onSpinWait();
                }
            });
            loop.after(Duration.ofMillis(1000), () -> log.add("next@" + loop.nanos() / 1_000_000));
            loop.sleep(Duration.ofMillis(1000));
        }
        assertThat(log).containsExactly("busy@10", "datagram@10", "next@1000");
    }

    @Test
    void socketsNeedAPacedLoop() {
        assertThatThrownBy(() -> time.addIo(wait -> false)).isInstanceOf(IllegalStateException.class);
    }
}
