package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.link.Unrestricted;
import org.collisionsim.mission.Mission;
import org.collisionsim.mission.MissionItem;
import org.collisionsim.mission.Scenario;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.emulator.EmulatedBackend;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.Isolated;

/**
 * Many consecutive runs in one JVM, as a night's Monte-Carlo battery: the heap after GC, the thread count and the
 * open file descriptors must end where they started, up to noise. Isolated, so no other test's threads or sockets
 * are counted. {@code -Dcollisionsim.soak.runs=300} for the long soak of docs/reliability.md.
 */
@Isolated
class SoakTest {

    /** High, for a cheap soak: the one-drone hop has no timing the protocol depends on. */
    private static final double SPEEDUP = 20;

    @TempDir
    Path temp;

    /** What is measured of the JVM. */
    record Gauge(long heapBytes, int threads, long fds) {
        static Gauge now() throws IOException {
            for (int i = 0; i < 3; i++) {
                System.gc();
            }
            try (Stream<Path> fds = Files.list(Path.of("/proc/self/fd"))) {
                return new Gauge(ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed(),
                        ManagementFactory.getThreadMXBean().getThreadCount(), fds.count());
            }
        }

        @Override
        public String toString() {
            return String.format(Locale.ROOT, "heap after GC %.1f MB, %d threads, %d open fds", heapBytes / 1e6,
                    threads, fds);
        }
    }

    /** One drone, 60 m north at 10 m/s. */
    private static Scenario hop() {
        GeoPoint a = new GeoPoint(39.48, -0.35, 5);
        GeoPoint b = new GeoPoint(39.48054, -0.35, 5);
        return new Scenario("hop", Path.of("hop"), List.of(new Mission("hop", Path.of("hop/mission.kml"),
                List.of(MissionItem.waypoint(a), MissionItem.waypoint(b)))), List.of(10.0));
    }

    @Test
    void consecutiveRunsLeakNoHeapThreadsOrFileDescriptors() throws Exception {
        int runs = Integer.getInteger("collisionsim.soak.runs", 15);
        Scenario hop = hop();
        Runner runner = new Runner();
        RunSpec first = spec(hop, 0);
        RunResult warmUp = runner.run(first, ExperimentListener.SILENT);
        assertThat(warmUp.outcome()).as("warm-up: %s", warmUp.abortReason()).isEqualTo("completed");
        Gauge start = Gauge.now();
        long wallStart = System.nanoTime();
        for (int i = 1; i <= runs; i++) {
            RunResult r = runner.run(spec(hop, i), ExperimentListener.SILENT);
            assertThat(r.outcome()).as("run %d: %s", i, r.abortReason()).isEqualTo("completed");
        }
        Gauge end = Gauge.now();
        System.out.printf(Locale.ROOT, "soak: %d runs in %.0f s; start: %s; end: %s%n", runs,
                (System.nanoTime() - wallStart) / 1e9, start, end);

        assertThat(end.threads()).as("threads: %s -> %s", start, end).isLessThanOrEqualTo(start.threads() + 3);
        assertThat(end.fds()).as("fds: %s -> %s", start, end).isLessThanOrEqualTo(start.fds() + 5);
        assertThat(end.heapBytes()).as("heap: %s -> %s", start, end).isLessThan(start.heapBytes() + (32L << 20));
    }

    private RunSpec spec(Scenario hop, int i) throws Exception {
        Path config = Flights.protocolConfig(temp);
        return new RunSpec(hop, EmulatedBackend.NAME, ExperimentConfig.defaults(1, SPEEDUP, 5, i), null,
                Path.of("config"), temp.resolve("run-" + i), ProtocolCatalog.builtIn().find("thesis").configure(config),
                MediumConfig.load(config), new Unrestricted(), Experiment.CollisionPolicy.STOP);
    }
}
