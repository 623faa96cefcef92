package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.api.io.TempDir;

/** Two {@code run} commands as separate processes, started at once with every option at its default port. */
@ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
class SharedMachineCliTest {

    /**
     * Lower than the in-process tests' 15: two cold JVMs start and compile at once, and a drone starved for the
     * 10 s (simulated) link timeout is declared lost; at 15 under load 13 one was.
     */
    private static final String SPEEDUP = "8";

    @TempDir
    Path temp;

    @Test
    void twoProcessesStartedAtOnceBothComplete() throws Exception {
        List<Process> processes = new ArrayList<>();
        try {
            for (int i = 0; i < 2; i++) {
                processes.add(new ProcessBuilder(javaCommand("run", Cli.THESIS.resolve("1-perpendicular").toString(),
                        "--speedup", SPEEDUP, "--out", temp.resolve("run-" + i).toString()))
                        .redirectErrorStream(true).redirectOutput(temp.resolve("run-" + i + ".log").toFile()).start());
            }
            for (int i = 0; i < 2; i++) {
                Path log = temp.resolve("run-" + i + ".log");
                assertThat(processes.get(i).waitFor(5, TimeUnit.MINUTES)).as("run %d ended", i).isTrue();
                assertThat(processes.get(i).exitValue()).as(() -> read(log)).isZero();
                assertThat(new ObjectMapper().readTree(temp.resolve("run-" + i).resolve("summary.json").toFile())
                        .get("outcome").asText()).isEqualTo("completed");
            }
        } finally {
            processes.forEach(Process::destroyForcibly);
        }
    }

    private static String read(Path log) {
        try {
            return Files.readString(log);
        } catch (IOException e) {
            return e.toString();
        }
    }

    /** This JVM's java and class path, so the children run the code under test. */
    static List<String> javaCommand(String... args) {
        List<String> cmd = new ArrayList<>(List.of(ProcessHandle.current().info().command().orElse("java"), "-cp",
                System.getProperty("java.class.path"), Main.class.getName()));
        cmd.addAll(List.of(args));
        return cmd;
    }
}
