package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.Set;
import java.util.stream.Stream;
import org.collisionsim.experiment.Outcome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * {@code collisionsim run} as a user starts it, in its own process: on the emulator it binds no socket at all
 * (read from /proc/net while it flies), and SIGTERM in any phase lands it, stops every vehicle and leaves complete
 * results with outcome {@code interrupted} (exit 130).
 */
@ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
class ChildProcessRunTest {

    @TempDir
    Path temp;

    /** One drone, 60 m north at 10 m/s: a run of a few seconds. */
    static Path tinyScenario(Path dir) throws IOException {
        Path s = Files.createDirectories(dir.resolve("tiny"));
        Files.writeString(s.resolve("mission.kml"), """
                <kml xmlns="http://www.opengis.net/kml/2.2"><Placemark><name>hop</name><LineString>
                <coordinates>-0.350000,39.480000 -0.350000,39.480540</coordinates>
                </LineString></Placemark></kml>
                """);
        Files.writeString(s.resolve("speeds.txt"), "10\n");
        return s;
    }

    private ChildCli run(Path scenario, String speedup) throws IOException {
        return ChildCli.start(temp.resolve("log.txt"), "run", scenario.toString(), "--speedup", speedup,
                "--protocol-config", Cli.protocolConfig(temp).toString(), "--out", temp.resolve("out").toString());
    }

    @Test
    void aPacedRunOnTheEmulatorBindsNoSocketAtAll() throws Exception {
        Set<ChildCli.BoundSocket> seen = new HashSet<>();
        try (ChildCli cli = run(tinyScenario(temp), "5")) { // low: the run must get through every phase
            while (cli.process().isAlive()) {
                seen.addAll(cli.sockets());
                Thread.sleep(20); // sampling period of the socket table
            }
            assertThat(cli.waitFor(5)).as(cli.output()).isZero();
        }
        // one engine: the emulator, the controller and the radio meet in memory, paced or not
        assertThat(seen).as("sockets seen").isEmpty();
    }

    @Test
    void aKmlThatIsNotUtf8IsOneLineOnTheTerminalAndNothingElse() throws Exception {
        Path s = tinyScenario(temp);
        Files.write(s.resolve("mission.kml"), new byte[] {'<', 'k', 'm', 'l', '>', (byte) 0xE7, (byte) 0xE7, '<'});
        try (ChildCli cli = run(s, Cli.SPEEDUP)) {
            assertThat(cli.waitFor(60)).isEqualTo(Main.EXIT_BAD_INPUT);
            // the JDK's XML parser printed "[Fatal Error] ..." by itself when it decoded the bytes
            assertThat(cli.output().lines()).singleElement().asString()
                    .isEqualTo("collisionsim: " + s.resolve("mission.kml") + ":1: not UTF-8 text");
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"phase: starting vehicles", "phase: take-off in progress", "phase: test in progress"})
    void sigtermInAnyPhaseLandsAndWritesCompleteResultsAsInterrupted(String phase) throws Exception {
        Path out = temp.resolve("out");
        try (ChildCli cli = run(Cli.THESIS.resolve("1-perpendicular"), "5")) {
            cli.awaitOutput(phase, 120);
            cli.process().destroy(); // SIGTERM
            assertThat(cli.waitFor(60)).as(cli.output()).isEqualTo(Outcome.INTERRUPTED.exitCode());
            assertThat(cli.output()).contains("SIGTERM received").contains("interrupted");
        }
        JsonNode summary = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        assertThat(summary.get("outcome").asText()).isEqualTo("interrupted");
        assertThat(out.resolve("summary.txt")).content().contains("interrupted");
        try (Stream<Path> files = Files.list(out)) {
            assertThat(files.map(p -> p.getFileName().toString())).contains("summary.json", "summary.txt",
                    "drone-1.csv", "drone-2.csv").noneMatch(n -> n.endsWith(".tmp"));
        }
    }
}
