package org.collisionsim.experiment;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * This process at one instant: wall clock, CPU time of all its threads, and resident memory (VmRSS of
 * /proc/self/status; -1 where there is no such file).
 */
public record ProcessSample(long wallNanos, long cpuNanos, long rssBytes) {

    private static final Path STATUS = Path.of("/proc/self/status");

    public static ProcessSample now() {
        com.sun.management.OperatingSystemMXBean os =
                (com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();
        return new ProcessSample(System.nanoTime(), os.getProcessCpuTime(), currentRssBytes());
    }

    /** CPU used between two samples, in percent of one core. */
    public double cpuPercentSince(ProcessSample before) {
        long wall = wallNanos - before.wallNanos;
        return wall <= 0 ? 0 : 100.0 * (cpuNanos - before.cpuNanos) / wall;
    }

    /** CPU time of this process's children and their children so far (the SITL processes), those alive now. */
    static long descendantsCpuNanos() {
        return ProcessHandle.current().descendants()
                .mapToLong(h -> h.info().totalCpuDuration().map(java.time.Duration::toNanos).orElse(0L)).sum();
    }

    static long currentRssBytes() {
        try {
            for (String line : Files.readAllLines(STATUS)) {
                if (line.startsWith("VmRSS:")) {
                    // "VmRSS:    123456 kB"
                    return Long.parseLong(line.substring(6).replace("kB", "").trim()) * 1024;
                }
            }
        } catch (IOException | NumberFormatException e) {
            // not Linux, or an unexpected format: report unknown
        }
        return -1;
    }
}
