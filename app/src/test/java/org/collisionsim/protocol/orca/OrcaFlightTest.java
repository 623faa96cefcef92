package org.collisionsim.protocol.orca;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import org.collisionsim.cli.Main;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The ORCA plug-in flown through the engine on virtual time, at its defaults: two drones head-on and four from the
 * compass points meeting in the middle pass without a collision (a collision stops the run, exit 3), each drone
 * leaving its mission and coming back to it.
 */
@ResourceLock("collisionsim-emulated-flights")
class OrcaFlightTest {

    @TempDir
    Path temp;

    @ParameterizedTest
    @ValueSource(strings = {"missions/thesis/2-head-on", "missions/multi/4-compass"})
    void passesWithoutACollision(String scenario) throws Exception {
        Path out = temp.resolve(Path.of(scenario).getFileName());
        StringWriter err = new StringWriter();
        int exit = Main.execute(new PrintWriter(new StringWriter(), true), new PrintWriter(err, true), "run",
                scenario, "--protocol", OrcaFactory.NAME, "--out", out.toString());
        assertThat(exit).as(err.toString()).isZero();
        String summary = Files.readString(out.resolve("summary.txt"));
        assertThat(summary).contains("outcome:             completed").contains("No collision.");
        String json = Files.readString(out.resolve("summary.json"));
        assertThat(json).contains("\"engagements\"").contains("\"resumes\"");
        assertThat(summary).doesNotContain("engagements=0,");
        assertThat(summary).doesNotContain("resumes=0,");
    }
}
