package org.collisionsim.battery;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.time.Instant;
import java.time.temporal.ChronoUnit;
import java.util.Locale;
import java.util.stream.Collectors;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;
import org.collisionsim.report.SummaryText;

/**
 * battery.log: one line per finished run, appended. Each line is one write in append mode, so that the workers
 * of this JVM and Slurm tasks on other nodes can share the file.
 */
public final class BatteryLog {

    public static final String FILE = "battery.log";

    private final Path file;

    public BatteryLog(Path batteryDir) {
        this.file = batteryDir.resolve(FILE);
    }

    public void finished(PlannedRun r, RunResult result, double wallS) {
        String flights = result.drones().stream()
                .map(d -> String.format(Locale.ROOT, "%d:%.1f s%s", d.id(), d.flightTimeS(), landing(d)))
                .collect(Collectors.joining(" "));
        append(String.format(Locale.ROOT, "%s %s: %s in %.1f s wall; flight %s; min sep %s; %d collisions%s",
                Instant.now().truncatedTo(ChronoUnit.SECONDS), r.label(), result.outcome(), wallS, flights,
                result.separations().brief(), result.collisions().size(),
                (result.abortReason() == null ? "" : "; " + result.abortReason())
                        + (result.protocolFailedDrones().isEmpty() ? ""
                                : "; protocol failed on " + SummaryText.failedDrones(result))));
    }

    public void failed(PlannedRun r, String reason, double wallS) {
        append(String.format(Locale.ROOT, "%s %s: FAILED in %.1f s wall: %s",
                Instant.now().truncatedTo(ChronoUnit.SECONDS), r.label(), wallS, reason));
    }

    private static String landing(DroneResult d) {
        return d.emergencyLanded() ? " (emergency landing)" : d.landed() ? "" : " (not landed)";
    }

    private synchronized void append(String line) {
        try {
            Files.createDirectories(file.getParent());
            Files.writeString(file, line + "\n", StandardCharsets.UTF_8, StandardOpenOption.CREATE,
                    StandardOpenOption.APPEND, StandardOpenOption.WRITE);
        } catch (IOException e) {
            System.err.println("warning: cannot write " + file + ": " + e.getMessage());
        }
    }
}
