package org.collisionsim.vehicle.sitl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Map;
import org.collisionsim.api.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The user-facing checks: binary, defaults file, speed-up. */
class SitlInputTest {

    private static final Path DEFAULTS = Path.of("config/sitl-defaults.param");

    @TempDir
    Path dir;

    private Path executable(String name) throws Exception {
        Path file = Files.writeString(dir.resolve(name), "#!/bin/sh\n");
        Files.setPosixFilePermissions(file, PosixFilePermissions.fromString("rwx------"));
        return file;
    }

    @Test
    void theOptionWinsOverTheEnvironment() throws Exception {
        Path option = executable("a");
        Path env = executable("b");
        assertThat(SitlBinary.resolve(option.toString(), Map.of("ARDUCOPTER_BIN", env.toString()))).isEqualTo(option);
        assertThat(SitlBinary.resolve(null, Map.of("ARDUCOPTER_BIN", env.toString()))).isEqualTo(env);
    }

    @Test
    void noBinaryGivenSaysHowToGiveOne() {
        assertThatThrownBy(() -> SitlBinary.resolve(null, Map.of())).isInstanceOf(InputException.class)
                .hasMessageContaining("--sitl-bin").hasMessageContaining("ARDUCOPTER_BIN");
    }

    @Test
    void aMissingOrNonExecutableBinaryIsNamed() throws Exception {
        Path missing = dir.resolve("nope");
        assertThatThrownBy(() -> SitlBinary.resolve(missing.toString(), Map.of()))
                .isInstanceOf(InputException.class).hasMessage(missing + ": SITL binary not found");
        Path plain = Files.writeString(dir.resolve("plain"), "x");
        assertThatThrownBy(() -> SitlBinary.resolve(null, Map.of("ARDUCOPTER_BIN", plain.toString())))
                .isInstanceOf(InputException.class).hasMessageContaining("not executable");
        assertThatThrownBy(() -> new SitlBackend(plain, DEFAULTS, dir, 1)).isInstanceOf(InputException.class)
                .hasMessageContaining(plain.toString());
    }

    @Test
    void theSpeedupMustBePositive() throws Exception {
        Path binary = executable("arducopter");
        assertThatThrownBy(() -> new SitlBackend(binary, DEFAULTS, dir, 0)).isInstanceOf(InputException.class)
                .hasMessageContaining("speed-up");
        assertThatThrownBy(() -> new SitlBackend(binary, DEFAULTS, dir, Double.NaN))
                .isInstanceOf(InputException.class);
    }

    @Test
    void theShippedDefaultsLoadAndGainTheDroneSystemId() throws Exception {
        SitlDefaults defaults = SitlDefaults.load(DEFAULTS);
        assertThat(defaults.forDrone(42)).contains("FRAME_CLASS 1").contains("FS_THR_ENABLE 0")
                .endsWith("\nSYSID_THISMAV 42\n");
    }

    @Test
    void aLineSitlWouldMisreadIsRejectedWithItsNumber() throws Exception {
        Path file = Files.writeString(dir.resolve("long.parm"), "FRAME_CLASS 1\n# " + "x".repeat(98) + "\n");
        assertThatThrownBy(() -> SitlDefaults.load(file)).isInstanceOf(InputException.class)
                .hasMessageStartingWith(file + ":2: line longer than 99");
        Path bad = Files.writeString(dir.resolve("bad.parm"), "# ok\n\nFRAME_CLASS one\n");
        assertThatThrownBy(() -> SitlDefaults.load(bad)).isInstanceOf(InputException.class)
                .hasMessageStartingWith(bad + ":3: expected NAME VALUE");
        assertThatThrownBy(() -> SitlDefaults.load(dir.resolve("missing.parm"))).isInstanceOf(InputException.class)
                .hasMessage(dir.resolve("missing.parm") + ": file not found");
    }

    @Test
    void windGoesIntoSitlsOwnParameters() throws Exception {
        SitlDefaults defaults = SitlDefaults.load(DEFAULTS);
        assertThat(defaults.withWind(org.collisionsim.vehicle.Wind.CALM)).isSameAs(defaults);
        String text = defaults.withWind(new org.collisionsim.vehicle.Wind(5, 270, 1.5)).forDrone(3);
        assertThat(text).contains("SIM_WIND_SPD 5.0\nSIM_WIND_DIR 270.0\nSIM_WIND_TURB 1.5\n", "SYSID_THISMAV 3");
        assertThat(text.lines()).allSatisfy(l -> assertThat(l.length()).isLessThanOrEqualTo(SitlDefaults.MAX_LINE_CHARS));
    }
}
