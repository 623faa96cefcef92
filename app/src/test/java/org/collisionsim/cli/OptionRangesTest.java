package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** Every numeric option is range-checked before anything starts; an unknown word gets picocli's hint, named once. */
class OptionRangesTest {

    @TempDir
    Path temp;

    private Cli.Result run(String... args) {
        List<String> all = new ArrayList<>(List.of("run", Cli.THESIS.resolve("1-perpendicular").toString(), "--out",
                temp.resolve("out").toString()));
        all.addAll(List.of(args));
        return Cli.execute(all.toArray(String[]::new));
    }

    private static void badInput(Cli.Result r, String... expected) {
        assertThat(r.exit()).as(r.err()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(r.errLines()).as(r.err()).hasSize(1);
        assertThat(r.errLines().get(0)).startsWith("collisionsim: ").contains(expected).doesNotContain("Exception");
    }

    @ParameterizedTest
    @CsvSource({
            "--speedup, 0, '--speedup: must be a number in (0, 1000], got 0'",
            "--speedup, 1e9, '--speedup: must be a number in (0, 1000]'",
            "--speedup, NaN, '--speedup: must be a number in (0, 1000], got NaN'",
            "--min-altitude, 0, '--min-altitude: must be a number in (0, 10000], got 0'",
            "--min-altitude, 20000, '--min-altitude: must be a number in (0, 10000]'",
            "--drones, 0, '--drones: must be at least 1'",
            "--link, fixed:0, '--link: expected unrestricted, fixed:R'",
            "--collisions, maybe, '--collisions: expected stop or record'"})
    void aRunOptionOutOfRangeIsOneLineNamingIt(String option, String value, String message) {
        badInput(run(option, value), message);
        assertThat(temp.resolve("out")).doesNotExist();
    }

    @Test
    void aZeroSafeDistanceIsRefusedWithFileLineAndKey() throws Exception {
        Path config = temp.resolve("p.properties");
        Files.writeString(config, "safe.distanceM = 0\nrisk.timeMs = 0\n");
        badInput(run("--protocol-config", config.toString()), config + ":1: safe.distanceM: must be in (0, 100000]");
    }

    @Test
    void aZeroRiskTimeIsRefusedRatherThanDisablingTheCheck() throws Exception {
        Path config = temp.resolve("p.properties");
        Files.writeString(config, "risk.timeMs = 0\n");
        badInput(run("--protocol-config", config.toString()), config + ":1: risk.timeMs: must be in [1, 86400000]");
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
            "emulate --home 39.48,-0.35,0,0 --speedup 0 | --speedup",
            "emulate --home 39.48,-0.35,0,0 --drones 256 | --drones: must be in [1, 255], got 256",
            "emulate --home 39.48,-0.35,0,720 | --home: altitude must be",
            "bench flight --drones 0 | --drones: must be in [1, 32767], got 0",
            "bench flight --drones 2 --duration 0 | --duration: must be a number in (0, 86400]"})
    void otherCommandsCheckTheirOptionsToo(String line, String message) {
        badInput(Cli.execute(line.split(" ")), message);
    }

    @Test
    void aResultsFolderThatCannotBeCreatedIsOneLineBeforeAnythingFlies() throws Exception {
        Path file = Files.writeString(temp.resolve("a-file"), "x");
        Cli.Result r = Cli.execute("run", Cli.THESIS.resolve("1-perpendicular").toString(), "--out",
                file.resolve("out").toString());
        badInput(r, file.resolve("out") + ": results folder cannot be created or written");
    }

    @Test
    void anUnknownCommandNamesTheProgramOnce() {
        Cli.Result r = Cli.execute("fly");
        assertThat(r.exit()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(r.err()).contains("Unmatched argument at index 0: 'fly'")
                .contains("Try 'collisionsim --help'.").doesNotContain("collisionsim collisionsim");
    }

    @Test
    void anUnknownOptionOfASubcommandNamesTheSubcommand() {
        Cli.Result r = Cli.execute("run", "--sped", "3", "x");
        assertThat(r.exit()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(r.err()).contains("--sped").contains("Try 'collisionsim run --help'.")
                .doesNotContain("collisionsim collisionsim", "Exception");
    }

    @Test
    void aMisspeltCommandGetsPicocliSuggestion() {
        Cli.Result r = Cli.execute("batery", "missions/thesis");
        assertThat(r.err()).contains("Did you mean", "battery").contains("Try 'collisionsim --help'.");
    }
}
