package org.collisionsim.cli;

import java.util.concurrent.atomic.AtomicInteger;
import org.collisionsim.experiment.Outcome;
import org.collisionsim.experiment.RunControl;
import sun.misc.Signal;

/**
 * Ctrl-C (SIGINT) or SIGTERM during a command: the first stops the run through its {@link RunControl} (every drone
 * lands, every vehicle and SITL process is stopped, the results so far are written with outcome
 * {@code interrupted}, exit 130); a second one exits at once, the shutdown hooks still ending SITL processes.
 *
 * <p>A signal handler, not a shutdown hook: once the JVM shuts down, the other hooks (SITL's, which kill its
 * processes) run at the same time as ours, and the run would see its vehicles die and abort instead of landing.
 * {@code sun.misc.Signal} is the JDK's supported way to handle a signal (module jdk.unsupported).
 */
@SuppressWarnings("removal")
final class SignalStop implements AutoCloseable {

    private static final String[] SIGNALS = {"INT", "TERM"};

    private final RunControl control = RunControl.automatic();
    private final AtomicInteger received = new AtomicInteger();
    private final sun.misc.SignalHandler[] previous = new sun.misc.SignalHandler[SIGNALS.length];

    SignalStop() {
        for (int i = 0; i < SIGNALS.length; i++) {
            previous[i] = Signal.handle(new Signal(SIGNALS[i]), this::onSignal);
        }
    }

    RunControl control() {
        return control;
    }

    /** Whether a signal asked to stop: a battery then runs no further scenario. */
    boolean signalled() {
        return received.get() > 0;
    }

    private void onSignal(Signal signal) {
        if (received.incrementAndGet() == 1) {
            System.err.println("collisionsim: SIG" + signal.getName() + " received: landing every drone and writing "
                    + "the results (again to quit at once)");
            control.stop("interrupted by SIG" + signal.getName());
        } else {
            // System.exit waits for the shutdown hooks, so it must not run on the signal's own thread
            new Thread(() -> System.exit(Outcome.INTERRUPTED.exitCode()), "collisionsim-exit").start();
        }
    }

    /** The command is done: signals get their usual meaning back. */
    @Override
    public void close() {
        for (int i = 0; i < SIGNALS.length; i++) {
            Signal.handle(new Signal(SIGNALS[i]), previous[i]);
        }
    }
}
