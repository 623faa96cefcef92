package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.collisionsim.battery.SlurmExecutor;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code battery --executor slurm} against a real Slurm (.ci/slurm-up starts a single-node one): the plan submitted
 * as one job array, its tasks run {@code battery-task}, and {@code battery-report} builds a battery.json like the
 * local executor's with the same seeds. On virtual time a run repeats to the byte, so the two battery.json are
 * identical, though the cluster's runs were cold JVMs on another schedule.
 * Skipped without sbatch, unless COLLISIONSIM_REQUIRE_SLURM is set (CI sets it, so it cannot skip there).
 */
@Tag("slurm")
@ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
class SlurmBatteryTest {

    private static final long DEADLINE_MS = TimeUnit.MINUTES.toMillis(5);
    private final ObjectMapper json = new ObjectMapper();

    @TempDir
    Path temp;

    @BeforeEach
    void needsSlurm() throws Exception {
        boolean answers = run("sinfo", "-h").exit() == 0;
        if (System.getenv("COLLISIONSIM_REQUIRE_SLURM") == null) {
            Assumptions.assumeTrue(answers, "no Slurm here (sinfo does not answer)");
        }
        assertThat(answers).as("Slurm is required (COLLISIONSIM_REQUIRE_SLURM) but sinfo does not answer").isTrue();
    }

    @Test
    void aJobArrayReportsTheSameBatteryAsTheLocalExecutor() throws Exception {
        Path dir = temp.resolve("battery");
        Cli.copyScenario("1-perpendicular", dir);
        Path protocol = Cli.protocolConfig(temp);
        Path cluster = temp.resolve("cluster");
        Path local = temp.resolve("local");
        String[] common = {"--runs", "1", "--seed", "4", "--protocol-config",
            protocol.toString()};

        Cli.Result submitted = Cli.execute(concat(new String[] {"battery", dir.toString(), "--executor", "slurm",
            "--array-size", "2", "--out", cluster.toString()}, common));
        assertThat(submitted.exit()).as(submitted.err()).isZero();
        assertThat(cluster.resolve("slurm/battery.sbatch")).content().contains("#SBATCH --array=0-1%2",
                "battery-task");
        String job = Files.readString(cluster.resolve("slurm").resolve(SlurmExecutor.JOBS_FILE)).strip();
        awaitJob(job, cluster);

        Cli.Result report = Cli.execute("battery-report", cluster.toString());
        assertThat(report.exit()).as(report.err()).isZero();
        Cli.Result localRun = Cli.execute(concat(new String[] {"battery", dir.toString(), "--jobs", "2", "--out",
            local.toString()}, common));
        assertThat(localRun.exit()).as(localRun.err()).isZero();

        JsonNode c = json.readTree(cluster.resolve("battery.json").toFile());
        assertThat(c.get("missing")).isEmpty();
        assertThat(c.get("scenarios").get(0).get("seeds")).hasSize(1);
        assertThat(cluster.resolve("battery.json")).hasSameBinaryContentAs(local.resolve("battery.json"));
        assertThat(cluster.resolve("battery.txt")).hasSameTextualContentAs(local.resolve("battery.txt"));
        assertThat(Files.readAllLines(cluster.resolve("battery.log"))).hasSize(2);
    }

    /** Polls squeue until the array has left the queue (not sbatch --wait, which a small cluster may refuse). */
    private static void awaitJob(String job, Path battery) throws Exception {
        long end = System.currentTimeMillis() + DEADLINE_MS;
        while (!run("squeue", "-h", "-j", job).out().isBlank()) {
            if (System.currentTimeMillis() > end) {
                run("scancel", job);
                throw new AssertionError("job " + job + " still queued after 5 min; " + taskOutput(battery));
            }
            TimeUnit.MILLISECONDS.sleep(250); // squeue is a remote call: a poll interval, not a wait for an event
        }
    }

    private static String taskOutput(Path battery) throws IOException {
        StringBuilder sb = new StringBuilder();
        try (var files = Files.list(battery.resolve("slurm"))) {
            for (Path f : files.filter(p -> p.toString().endsWith(".out")).toList()) {
                sb.append(f.getFileName()).append(":\n").append(Files.readString(f));
            }
        }
        return sb.toString();
    }

    private static String[] concat(String[] a, String[] b) {
        String[] out = new String[a.length + b.length];
        System.arraycopy(a, 0, out, 0, a.length);
        System.arraycopy(b, 0, out, a.length, b.length);
        return out;
    }

    private record Output(int exit, String out) {
    }

    private static Output run(String... command) throws InterruptedException {
        try {
            Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
            String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
            return p.waitFor(30, TimeUnit.SECONDS) ? new Output(p.exitValue(), out) : new Output(-1, out);
        } catch (IOException notInstalled) {
            return new Output(-1, notInstalled.getMessage());
        }
    }
}
