package org.collisionsim.gui;

import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;
import javax.swing.SwingUtilities;
import org.collisionsim.api.InputException;

/**
 * Runs a dialog's checks (which read files) on one worker thread and hands the newest result back on the event
 * thread; results of checks overtaken by a later edit are dropped.
 */
final class BackgroundCheck<T> implements AutoCloseable {

    /** A check that may fail with a message for the user. */
    interface Work<T> {
        T call() throws InputException;
    }

    private final ExecutorService worker;
    private final AtomicLong latest = new AtomicLong();

    BackgroundCheck(String name) {
        worker = Executors.newSingleThreadExecutor(r -> {
            Thread t = new Thread(r, name);
            t.setDaemon(true);
            return t;
        });
    }

    void submit(Work<T> work, Consumer<T> ok, Consumer<String> failed) {
        long seq = latest.incrementAndGet();
        worker.execute(() -> {
            if (seq != latest.get()) {
                return;
            }
            try {
                T result = work.call();
                SwingUtilities.invokeLater(() -> {
                    if (seq == latest.get()) {
                        ok.accept(result);
                    }
                });
            } catch (InputException | RuntimeException e) {
                String message = e instanceof InputException ? e.getMessage() : e.toString();
                SwingUtilities.invokeLater(() -> {
                    if (seq == latest.get()) {
                        failed.accept(message);
                    }
                });
            }
        });
    }

    @Override
    public void close() {
        worker.shutdownNow();
    }
}
