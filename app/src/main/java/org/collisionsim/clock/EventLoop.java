package org.collisionsim.clock;

import java.io.IOException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.PriorityQueue;
import java.util.concurrent.CancellationException;
import java.util.concurrent.Delayed;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.LockSupport;
import java.util.function.Consumer;

/**
 * The run's one engine: a discrete-event schedule that is both the run's clock and its scheduler. Events run on the
 * thread that drives the run, when it waits ({@link #idle}, {@link #sleep}, {@link #runUntil}), in order of their
 * simulated time and, at equal times, of their scheduling.
 *
 * <p>{@link #virtual()} runs them as fast as the CPU allows: nothing reads the wall clock, so a run gives the same
 * sequence of events on any machine and under any load. {@link #paced} runs the very same schedule no earlier than
 * wall time × speed-up, as ns-3's real-time simulator paces its single event list (best effort): an event whose
 * wall deadline has passed runs at once, so when the host falls behind the events run late, the achieved speed-up
 * drops ({@link #pacing()}) and the loop catches up as soon as it can; nothing is skipped and simulated time never
 * jumps ahead of the events. Sockets ({@link IoSource}) are polled inside the loop while it waits for the next
 * deadline, and before any overdue event, so that a frame that arrived before an event's wall deadline is always
 * handled before that event runs: a reply waiting in a socket is never judged late because the host was slow; a loop
 * that catches up keeps reading them every few milliseconds.
 */
public final class EventLoop implements SimClock, SimScheduler {

    /** With nothing scheduled, a driver's wait still lets this much simulated time pass, so deadlines expire. */
    private static final long EMPTY_STEP_NANOS = 100_000_000L;
    /**
     * A driver's wait runs at least this much simulated time: its checks (landed? stalled? a deadline?) need not
     * run between events a millisecond apart, and cost more than the events themselves when they do.
     */
    private static final long IDLE_QUANTUM_NANOS = 10_000_000L;

    /**
     * While it catches up, a loop behind its deadlines still reads its sockets this often (wall time): a catch-up
     * of many simulated seconds must not leave the vehicles' frames unread, as if they had gone silent.
     */
    private static final long CATCH_UP_POLL_NANOS = 5_000_000L;

    /** Sockets read on the loop's thread; whatever they dispatch runs there too. */
    public interface IoSource {
        /**
         * Waits at most {@code waitWallNanos} of wall time (0: only what is ready now) for input, and handles it.
         *
         * @return whether anything was handled (it may have scheduled events)
         */
        boolean poll(long waitWallNanos) throws IOException;
    }

    /**
     * How a paced loop kept to its pace: the speed-up asked for, the one achieved (simulated time over wall time
     * since the loop began), and the longest an event ran after its wall deadline. NaN figures on virtual time.
     */
    public record Pacing(double requestedSpeedup, double achievedSpeedup, double maxLagWallS) {
        /** The fields a results file gives them, apart from everything a run computes. */
        public String describe() {
            return String.format(Locale.ROOT, "speed-up %.1f asked, %.2f achieved, events up to %.2f s late",
                    requestedSpeedup, achievedSpeedup, maxLagWallS);
        }
    }

    private final PriorityQueue<Event> queue = new PriorityQueue<>();
    /** Simulated seconds per wall second; 0 on virtual time. */
    private final double speedup;
    private long wallEpochNanos;
    private final List<IoSource> io = new ArrayList<>();
    private Consumer<String> failures = line -> {
        throw new IllegalStateException(line);
    };
    private long nowNanos;
    private long nextSeq;
    /** The thread running events right now: events must not wait on the schedule that runs them. */
    private Thread runner;
    /** Wall time of the last poll of the sockets: everything that had arrived by then has been handled. */
    private long polledWallNanos;
    private long maxLagWallNanos;

    private EventLoop(double speedup) {
        this.speedup = speedup;
        this.wallEpochNanos = speedup > 0 ? System.nanoTime() : 0;
        this.polledWallNanos = wallEpochNanos;
    }

    /** As fast as the CPU allows, the same on every machine. */
    public static EventLoop virtual() {
        return new EventLoop(0);
    }

    /** No earlier than wall time × {@code speedup}, from now on. */
    public static EventLoop paced(double speedup) {
        if (!(speedup > 0) || Double.isInfinite(speedup)) {
            throw new IllegalArgumentException("speedup must be a positive number, got " + speedup);
        }
        return new EventLoop(speedup);
    }

    /** Whether events wait for the wall clock. */
    public boolean isPaced() {
        return speedup > 0;
    }

    /**
     * Where an event that throws is reported (one line naming the exception), instead of failing the run's driver:
     * the run records it as a warning and decides what it costs. Without one, the driver gets the exception.
     */
    public synchronized void onFailure(Consumer<String> sink) {
        failures = sink;
    }

    /** Sockets to poll on the loop's thread; only on a paced loop (virtual time has no wall clock to wait on). */
    public synchronized void addIo(IoSource source) {
        if (!isPaced()) {
            throw new IllegalStateException("sockets need a paced loop: virtual time does not wait for them");
        }
        io.add(source);
    }

    public synchronized void removeIo(IoSource source) {
        io.remove(source);
    }

    @Override
    public synchronized long nanos() {
        return nowNanos;
    }

    /** Virtual time has no wall-clock pace; timeouts given "in wall time" count as simulated time. */
    @Override
    public double speedup() {
        return isPaced() ? speedup : 1.0;
    }

    /** The pace so far; NaN figures on virtual time. */
    public synchronized Pacing pacing() {
        if (!isPaced()) {
            return new Pacing(Double.NaN, Double.NaN, Double.NaN);
        }
        double wallS = (System.nanoTime() - wallEpochNanos) / 1e9;
        return new Pacing(speedup, wallS > 0 ? nowNanos / 1e9 / wallS : speedup, maxLagWallNanos / 1e9);
    }

    /**
     * The driver held the loop on purpose (starting vehicle processes, which can take a minute for a hundred SITLs):
     * the wall time that took is no lateness, so the pace starts again from now instead of catching up on it.
     */
    public synchronized void resync() {
        if (isPaced()) {
            wallEpochNanos = System.nanoTime() - (long) (nowNanos / speedup);
            polledWallNanos = wallEpochNanos;
            maxLagWallNanos = 0;
        }
    }

    @Override
    public void sleep(Duration simDuration) {
        runUntil(nanos() + simDuration.toNanos());
    }

    @Override
    public SimClock clock() {
        return this;
    }

    @Override
    public ScheduledFuture<?> every(Duration simInitialDelay, Duration simPeriod, Runnable task) {
        if (simPeriod.isNegative() || simPeriod.isZero()) {
            throw new IllegalArgumentException("period must be positive, got " + simPeriod);
        }
        return schedule(simInitialDelay.toNanos(), simPeriod.toNanos(), task);
    }

    @Override
    public ScheduledFuture<?> after(Duration simDelay, Runnable task) {
        return schedule(simDelay.toNanos(), 0, task);
    }

    @Override
    public void execute(Runnable task) {
        schedule(0, 0, task);
    }

    /**
     * Runs the next {@value #IDLE_QUANTUM_NANOS} ns of events, or up to the next event if that is later (or lets
     * {@value #EMPTY_STEP_NANOS} ns pass when nothing is scheduled).
     */
    @Override
    public void idle() {
        long next;
        synchronized (this) {
            Event head = head();
            next = head == null ? nowNanos + EMPTY_STEP_NANOS : Math.max(nowNanos + IDLE_QUANTUM_NANOS, head.timeNanos);
        }
        runUntil(next);
    }

    /** Runs every event due at or before {@code simNanos}, then sets the clock to it. */
    public void runUntil(long simNanos) {
        synchronized (this) {
            if (runner != null) {
                throw new IllegalStateException("an event waited on the event loop (" + runner.getName() + ")");
            }
            runner = Thread.currentThread();
        }
        try {
            while (true) {
                Event head;
                synchronized (this) {
                    head = head();
                }
                long until = head == null || head.timeNanos > simNanos ? simNanos : head.timeNanos;
                if (isPaced() && !awaitWall(until)) {
                    continue; // the sockets brought something: it may have scheduled an earlier event
                }
                Event due = nextDue(simNanos);
                if (due == null) {
                    break;
                }
                run(due);
            }
        } finally {
            synchronized (this) {
                runner = null;
                nowNanos = Math.max(nowNanos, simNanos);
            }
        }
    }

    /** Events scheduled and not yet run or cancelled. */
    public synchronized int pending() {
        return (int) queue.stream().filter(e -> !e.cancelled).count();
    }

    @Override
    public synchronized void close() {
        queue.forEach(e -> e.cancelled = true);
        queue.clear();
        io.clear();
    }

    /**
     * Waits until the wall deadline of simulated instant {@code simNanos}, reading the sockets meanwhile; an overdue
     * instant only reads what the sockets hold. False when input was handled before the deadline (the clock then
     * stands at the instant of its arrival).
     */
    private boolean awaitWall(long simNanos) {
        long deadline = wallEpochNanos + (long) (simNanos / speedup);
        while (true) {
            long wall = System.nanoTime();
            long left = deadline - wall;
            if (left <= 0) {
                maxLagWallNanos = Math.max(maxLagWallNanos, -left);
                if (!io.isEmpty() && (polledWallNanos - deadline < 0 || wall - polledWallNanos > CATCH_UP_POLL_NANOS)) {
                    poll(0); // what arrived by the deadline is handled before the event; and catching up reads on
                }
                return true;
            }
            if (io.isEmpty()) {
                LockSupport.parkNanos(left);
            } else if (poll(left)) {
                synchronized (this) {
                    long arrival = (long) ((System.nanoTime() - wallEpochNanos) * speedup);
                    nowNanos = Math.max(nowNanos, Math.min(arrival, simNanos));
                }
                return false;
            }
        }
    }

    private boolean poll(long waitWallNanos) {
        boolean handled = false;
        long at = System.nanoTime(); // what had arrived by now is read: the waiting poll reads it when it returns
        for (int i = 0; i < io.size(); i++) { // no copy: sources are added and removed between polls, not in one
            IoSource s = io.get(i);
            try {
                // only the first waits: the others are read at once after it
                handled |= s.poll(handled ? 0 : waitWallNanos);
            } catch (IOException | RuntimeException e) {
                fail("socket poll failed: " + e);
            }
            waitWallNanos = 0;
        }
        polledWallNanos = at;
        return handled;
    }

    private Event head() {
        while (!queue.isEmpty() && queue.peek().cancelled) {
            queue.poll();
        }
        return queue.peek();
    }

    private synchronized Event nextDue(long simNanos) {
        Event e = head();
        if (e == null || e.timeNanos > simNanos) {
            return null;
        }
        queue.poll();
        nowNanos = Math.max(nowNanos, e.timeNanos);
        return e;
    }

    private void run(Event e) {
        try {
            e.task.run();
        } catch (RuntimeException ex) {
            fail("an event failed: " + ex);
        }
        synchronized (this) {
            if (e.periodNanos > 0 && !e.cancelled) {
                e.timeNanos += e.periodNanos;
                e.seq = nextSeq++;
                queue.add(e);
            } else {
                e.done = true;
            }
        }
    }

    private void fail(String line) {
        Consumer<String> sink;
        synchronized (this) {
            sink = failures;
        }
        sink.accept(line);
    }

    private synchronized Event schedule(long delayNanos, long periodNanos, Runnable task) {
        Event e = new Event(nowNanos + Math.max(0, delayNanos), nextSeq++, periodNanos, task);
        queue.add(e);
        return e;
    }

    /** One scheduled task; a periodic one is put back after each run, at fixed rate. */
    private final class Event implements ScheduledFuture<Object> {
        private long timeNanos;
        private long seq;
        private final long periodNanos;
        private final Runnable task;
        private volatile boolean cancelled;
        private volatile boolean done;

        Event(long timeNanos, long seq, long periodNanos, Runnable task) {
            this.timeNanos = timeNanos;
            this.seq = seq;
            this.periodNanos = periodNanos;
            this.task = task;
        }

        @Override
        public long getDelay(TimeUnit unit) {
            synchronized (EventLoop.this) {
                return unit.convert(timeNanos - nowNanos, TimeUnit.NANOSECONDS);
            }
        }

        @Override
        public int compareTo(Delayed other) {
            Event o = (Event) other;
            int byTime = Long.compare(timeNanos, o.timeNanos);
            return byTime != 0 ? byTime : Long.compare(seq, o.seq);
        }

        @Override
        public boolean cancel(boolean mayInterruptIfRunning) {
            if (done || cancelled) {
                return false;
            }
            cancelled = true;
            return true;
        }

        @Override
        public boolean isCancelled() {
            return cancelled;
        }

        @Override
        public boolean isDone() {
            return done || cancelled;
        }

        /** Nothing may block on the loop: the result of a task that has run, never a wait. */
        @Override
        public Object get() {
            if (cancelled) {
                throw new CancellationException();
            }
            if (!done) {
                throw new IllegalStateException("the event has not run yet, and nothing may wait on the event loop");
            }
            return null;
        }

        @Override
        public Object get(long timeout, TimeUnit unit) {
            return get();
        }
    }
}
