package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.collisionsim.experiment.Outcome;
import org.collisionsim.vehicle.sitl.RealSitl;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code collisionsim run --backend sitl} as a child process against real arducopter processes: SIGTERM in the
 * test leaves no arducopter behind (checked from /proc) and complete results marked interrupted; an arducopter
 * killed with SIGKILL mid-test is named within seconds, the other drone lands, exit 4, every file written.
 */
@Tag("sitl")
class SitlChildProcessTest {

    @TempDir
    Path temp;

    private ChildCli run(Path out) throws IOException {
        return ChildCli.start(temp.resolve("log.txt"), "run", Cli.THESIS.resolve("1-perpendicular").toString(),
                "--backend", "sitl", "--sitl-bin", RealSitl.binaryOrSkip().toString(), "--speedup", "3",
                "--protocol-config", Cli.protocolConfig(temp).toString(), "--out", out.toString());
    }

    /** The arducopter processes working in the run's results folder (SITL's cwd is out/sitl-n). */
    static List<ProcessHandle> arducoptersUnder(Path out) {
        Path root = out.toAbsolutePath().normalize();
        return ProcessHandle.allProcesses().filter(p -> p.info().command().orElse("").endsWith("arducopter"))
                .filter(p -> {
                    try {
                        return Files.readSymbolicLink(Path.of("/proc", Long.toString(p.pid()), "cwd")).startsWith(root);
                    } catch (IOException gone) {
                        return false;
                    }
                }).toList();
    }

    @Test
    void sigtermDuringTheTestLeavesNoArducopterAndCompleteResults() throws Exception {
        Path out = temp.resolve("out");
        String log;
        try (ChildCli cli = run(out)) {
            cli.awaitOutput("phase: test in progress", 240);
            assertThat(arducoptersUnder(out)).hasSize(2);
            cli.process().destroy();
            assertThat(cli.waitFor(120)).as(cli.output()).isEqualTo(Outcome.INTERRUPTED.exitCode());
            log = cli.output();
        }
        assertThat(arducoptersUnder(out)).isEmpty();
        JsonNode summary = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        assertThat(summary.get("outcome").asText()).as(log).isEqualTo("interrupted");
        try (Stream<Path> files = Files.list(out)) {
            assertThat(files.map(p -> p.getFileName().toString())).contains("summary.json", "summary.txt",
                    "drone-1.csv", "drone-2.csv").noneMatch(n -> n.endsWith(".tmp"));
        }
    }

    @Test
    void anArducopterKilledMidTestAbortsTheRunNamingTheDrone() throws Exception {
        Path out = temp.resolve("out");
        String log;
        try (ChildCli cli = run(out)) {
            cli.awaitOutput("phase: test in progress", 240);
            ProcessHandle one = arducoptersUnder(out).stream()
                    .filter(p -> p.info().arguments().map(a -> String.join(" ", a).contains("-I0")
                            || String.join(" ", a).contains("-I 0")).orElse(false))
                    .findFirst().orElseGet(() -> arducoptersUnder(out).get(0));
            long killedAt = System.nanoTime();
            assertThat(one.destroyForcibly()).isTrue(); // SIGKILL
            cli.awaitOutput("aborting: drone", 30);
            double seconds = (System.nanoTime() - killedAt) / 1e9;
            System.out.printf("SIGKILL of arducopter to 'aborting': %.1f s wall%n", seconds);
            assertThat(seconds).as("abort reported after %.1f s", seconds).isLessThan(15);
            assertThat(cli.waitFor(180)).as(cli.output()).isEqualTo(4);
            log = cli.output();
        }
        assertThat(arducoptersUnder(out)).isEmpty();
        JsonNode summary = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        assertThat(summary.get("outcome").asText()).isEqualTo("aborted");
        assertThat(summary.get("abortReason").asText()).startsWith("drone ");
        long landed = Stream.of(summary.get("drones").get(0), summary.get("drones").get(1))
                .filter(d -> d.get("landed").asBoolean()).count();
        assertThat(landed).as("the other drone landed:\n%s", log).isEqualTo(1);
    }
}
