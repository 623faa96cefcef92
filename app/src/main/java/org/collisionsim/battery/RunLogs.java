package org.collisionsim.battery;

import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.collisionsim.experiment.ConsoleProgress;
import org.collisionsim.experiment.ExperimentListener;

/** run.log in each run's folder: the lines {@code run} would print, one file open per run under way. */
public final class RunLogs implements AutoCloseable {

    public static final String FILE = "run.log";

    private final RunTask task;
    private final Map<PlannedRun, PrintStream> open = new ConcurrentHashMap<>();

    public RunLogs(RunTask task) {
        this.task = task;
    }

    /** The listener that writes run {@code r}'s run.log (its folder made first). */
    public ExperimentListener open(PlannedRun r) {
        try {
            Path folder = task.folder(r);
            Files.createDirectories(folder);
            PrintStream log = new PrintStream(Files.newOutputStream(folder.resolve(FILE)), true,
                    StandardCharsets.UTF_8);
            open.put(r, log);
            return new ConsoleProgress(log, "");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Closes the run.log of a run that has ended. */
    public void close(PlannedRun r) {
        PrintStream log = open.remove(r);
        if (log != null) {
            log.close();
        }
    }

    @Override
    public void close() {
        new ArrayList<>(open.keySet()).forEach(this::close);
    }
}
