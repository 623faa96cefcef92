package org.collisionsim.protocol.thesis;

import org.collisionsim.api.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Map;
import java.util.stream.Collectors;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class ProtocolConfigLoaderTest {

    @TempDir
    Path dir;

    @Test
    void shippedFileHoldsEveryKeyAtItsDefault() throws Exception {
        Path shipped = Path.of("config/protocol.properties");
        assertThat(ProtocolConfigLoader.load(shipped)).isEqualTo(ProtocolConfig.defaults());
        String text = Files.readString(shipped);
        for (String key : ProtocolConfigLoader.toProperties(ProtocolConfig.defaults()).keySet()) {
            assertThat(text).as("key %s in the shipped file", key).containsPattern("(?m)^" + key.replace(".", "\\.") + " =");
        }
    }

    @Test
    void emptyFileGivesTheDefaults() throws Exception {
        assertThat(ProtocolConfigLoader.load(write("# nothing\n\n"))).isEqualTo(ProtocolConfig.defaults());
    }

    @Test
    void readsValuesAndKeepsDefaultsForTheRest() throws Exception {
        ProtocolConfig c = ProtocolConfigLoader.load(write("""
                beacon.periodMs=100
                risk.distanceM : 25.5
                ! another comment style
                beacon.maxPoints = 120
                """));
        assertThat(c.beaconPeriod()).isEqualTo(Duration.ofMillis(100));
        assertThat(c.riskDistanceM()).isEqualTo(25.5);
        assertThat(c.maxPoints()).isEqualTo(120);
        assertThat(c.safeDistanceM()).isEqualTo(7.5);
        assertThat(c.deadlockTimeout()).isEqualTo(Duration.ofSeconds(120));
    }

    @Test
    void propertiesRoundTripThroughAFile() throws Exception {
        ProtocolConfig c = ProtocolConfigLoader.load(write("safe.distanceM=9\nbeacon.perRenewal=3\nrisk.timeMs=750\n"));
        Map<String, String> props = ProtocolConfigLoader.toProperties(c);
        assertThat(props).hasSize(ProtocolConfig.class.getRecordComponents().length)
                .containsEntry("safe.distanceM", "9.0").containsEntry("beacon.perRenewal", "3")
                .containsEntry("risk.timeMs", "750");
        String file = props.entrySet().stream().map(e -> e.getKey() + "=" + e.getValue()).collect(Collectors.joining("\n"));
        assertThat(ProtocolConfigLoader.load(write(file))).isEqualTo(c);
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
            "beacon.periodMs=                  | beacon.periodMs: missing value",
            "risk.distanceM = -1               | risk.distanceM: must be in (0, 100000], got -1",
            "risk.distanceM = twenty           | risk.distanceM: not a number",
            "risk.distanceM = NaN              | risk.distanceM: must be in (0, 100000], got NaN",
            "risk.distanceM = Infinity         | risk.distanceM: must be in (0, 100000]",
            "safe.distanceM = 0                | safe.distanceM: must be in (0, 100000], got 0",
            "collision.distanceM = 0           | collision.distanceM: must be in (0, 100000]",
            "risk.timeMs = 0                   | risk.timeMs: must be in [1, 86400000], got 0",
            "beacon.hopMs = 0                  | beacon.hopMs: must be in [1, 86400000]",
            "deadlock.timeoutMs = 9223372036854775807 | deadlock.timeoutMs: must be in [1, 86400000]",
            "beacon.perRenewal = 0             | beacon.perRenewal: must be in [1, 1000]",
            "beacon.minSpeedMps = -0.5         | beacon.minSpeedMps: must be in [0, 1000]",
            "beacon.periodMs = -200            | beacon.periodMs: must be in [1, 86400000]",
            "beacon.periodMs = 0               | beacon.periodMs: must be in [1, 86400000]",
            "beacon.periodMs = 0.2             | beacon.periodMs: not a whole number",
            "beacon.maxPoints = 121            | beacon.maxPoints: must be in [1, 120]",
            "broker.port = 0                   | unknown key 'broker.port'",
            "beacon.periodMS = 200             | unknown key 'beacon.periodMS'",
            "just some words                   | expected key = value"})
    void badLinesNameFileLineAndKey(String line, String message) throws IOException {
        Path file = write("# header\nrisk.altitudeM = 40\n" + line + "\n");
        assertThatThrownBy(() -> ProtocolConfigLoader.load(file))
                .isInstanceOf(InputException.class)
                .hasMessageStartingWith(file + ":3: " + message)
                .satisfies(e -> assertThat(((InputException) e).line()).isEqualTo(3));
    }

    @Test
    void everyShippedDefaultIsInsideItsRange() throws Exception {
        // The defaults pass the table: a range too tight for SPEC §8 would refuse the shipped file.
        String file = ProtocolConfigLoader.toProperties(ProtocolConfig.defaults()).entrySet().stream()
                .map(e -> e.getKey() + " = " + e.getValue()).collect(Collectors.joining("\n"));
        assertThat(ProtocolConfigLoader.load(write(file))).isEqualTo(ProtocolConfig.defaults());
    }

    @Test
    void repeatedKeyIsAnError() throws IOException {
        Path file = write("risk.distanceM=20\nrisk.distanceM=30\n");
        assertThatThrownBy(() -> ProtocolConfigLoader.load(file))
                .hasMessage(file + ":2: risk.distanceM: already set on line 1");
    }

    @Test
    void missingFileIsAnInputError() {
        Path file = dir.resolve("absent.properties");
        assertThatThrownBy(() -> ProtocolConfigLoader.load(file))
                .isInstanceOf(InputException.class)
                .hasMessage(file + ": file not found");
    }

    private Path write(String text) throws IOException {
        Path file = dir.resolve("protocol.properties");
        Files.writeString(file, text);
        return file;
    }
}
