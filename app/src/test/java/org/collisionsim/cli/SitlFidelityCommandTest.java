package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.collisionsim.vehicle.sitl.RealSitl;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * {@code bench fidelity} on thesis scenario 1: two real arducopter processes at speed-up 5 against the emulator, each
 * drone's phases side by side on its own clock, and the flight times within the 1 % of issue 19.
 */
@Tag("sitl")
class SitlFidelityCommandTest {

    @TempDir
    Path temp;

    @Test
    void scenarioOneOnSitlAndTheEmulatorAgreePhaseByPhase() throws Exception {
        Path record = temp.resolve("recorded.properties");
        StringWriter text = new StringWriter();
        int code = new CommandLine(new Main()).setOut(new PrintWriter(text, true)).execute("bench", "fidelity",
                "missions/thesis/1-perpendicular", "--sitl-bin", RealSitl.binaryOrSkip().toString(), "--speedup", "5",
                "--out", temp.resolve("runs").toString(), "--record", record.toString());
        String out = text.toString();

        assertThat(out).contains("1-perpendicular: SITL vs the emulator", "drone 1 (10.0 m/s)", "drone 2 (10.0 m/s)",
                "acceleration to cruise", "touchdown to disarm", "largest position error at equal time since AUTO");
        Matcher totals = Pattern.compile("total \\(flight time\\)\\s+([0-9.]+) s\\s+([0-9.]+) s").matcher(out);
        for (int drone = 1; drone <= 2; drone++) {
            assertThat(totals.find()).as(out).isTrue();
            double sitl = Double.parseDouble(totals.group(1));
            double emulator = Double.parseDouble(totals.group(2));
            assertThat(sitl).as(out).isBetween(160.0, 175.0);
            assertThat(Math.abs(emulator - sitl) / sitl).as(out).isLessThanOrEqualTo(0.01);
        }
        // every phase within its bound, or exit code 1 names the one that is not
        assertThat(code).as(out).isZero();
        assertThat(Files.readString(record)).contains("1.totalS=", "2.totalS=", "--speedup 5.0");
        assertThat(Files.isDirectory(temp.resolve("runs").resolve("sitl"))).isTrue();
    }
}
