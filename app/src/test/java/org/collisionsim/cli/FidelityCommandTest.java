package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code bench fidelity} without SITL: against recorded phases, and what it refuses in one line. */
class FidelityCommandTest {

    private static final Path RECORDED = Path.of("app", "src", "test", "resources", "org", "collisionsim", "fidelity",
            "1-perpendicular-sitl.properties");

    @TempDir
    Path temp;

    private record Result(int code, String out, String err) {
    }

    /** As {@link Cli#execute}, keeping the standard output too: the table is printed there. */
    private static Result run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code;
        try (PrintWriter o = new PrintWriter(out, true); PrintWriter e = new PrintWriter(err, true)) {
            code = Main.execute(o, e, args);
        }
        return new Result(code, out.toString(), err.toString());
    }

    @Test
    void againstRecordedPhasesItPrintsBothDronesSideBySide() {
        Result r = run("bench", "fidelity", "missions/thesis/1-perpendicular", "--reference", RECORDED.toString(),
                "--out", temp.toString());
        assertThat(r.code()).as(r.out() + r.err()).isZero();
        assertThat(r.out()).contains("1-perpendicular: recorded vs the emulator", "drone 1 (10.0 m/s)",
                "drone 2 (10.0 m/s)", "total (flight time)", "every phase within its bound")
                .doesNotContain("largest position error");
        assertThat(temp.resolve("emulator").resolve("summary.json")).exists();
    }

    @Test
    void aResultsFolderOfAnotherScenarioOrMixedOptionsAreRefused() {
        Result mixed = run("bench", "fidelity", "missions/thesis/1-perpendicular", "--reference",
                RECORDED.toString(), "--record", temp.resolve("x").toString());
        assertThat(mixed.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(mixed.err()).contains("--reference: compares with recorded phases");

        Path folder = Path.of("app", "src", "test", "resources", "org", "collisionsim", "fidelity",
                "sitl-1-perpendicular-drone-1");
        Result other = run("bench", "fidelity", "missions/thesis/2-head-on", "--sitl-results", folder.toString(),
                "--out", temp.toString());
        assertThat(other.code()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(other.err()).contains("a run of 1-perpendicular, not of 2-head-on").doesNotContain("Exception");
    }
}
