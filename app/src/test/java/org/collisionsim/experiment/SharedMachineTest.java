package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.link.Unrestricted;
import org.collisionsim.mission.Scenario;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.emulator.EmulatedBackend;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.api.io.TempDir;

/** Two protocol runs started at once in one JVM, both on the default protocol configuration: nothing shared. */
@ResourceLock(Flights.ONE_FLIGHT_AT_A_TIME)
class SharedMachineTest {

    @TempDir
    Path temp;

    @Test
    void twoRunsAtOnceInOneJvmBothComplete() throws Exception {
        Scenario scenario = Flights.scenario("1-perpendicular");
        ExecutorService pool = Executors.newFixedThreadPool(2);
        try {
            List<Flights.Log> logs = List.of(new Flights.Log(), new Flights.Log());
            List<CompletableFuture<RunResult>> runs = List.of(0, 1).stream().map(i -> CompletableFuture.supplyAsync(
                    () -> run(scenario, temp.resolve("run-" + i), logs.get(i)), pool)).toList();
            for (int i = 0; i < 2; i++) {
                RunResult r = runs.get(i).join();
                assertThat(r.outcome()).as(logs.get(i)::toString).isEqualTo("completed");
                assertThat(r.beacons().delivered()).as("beacons reached run %d's own radios", i).isPositive();
                assertThat(temp.resolve("run-" + i).resolve("summary.json")).exists();
            }
        } finally {
            pool.shutdownNow();
        }
    }

    private static RunResult run(Scenario scenario, Path out, Flights.Log log) {
        try {
            RunSpec spec = new RunSpec(scenario, EmulatedBackend.NAME,
                    ExperimentConfig.defaults(scenario.droneCount(), Flights.SPEEDUP, 5, Flights.SEED), null,
                    Path.of("config"), out, ProtocolCatalog.builtIn().find("thesis").configure(null),
                    MediumConfig.defaults(), new Unrestricted(), Experiment.CollisionPolicy.STOP);
            return new Runner().run(spec, log);
        } catch (Exception e) {
            throw new IllegalStateException(e);
        }
    }
}
