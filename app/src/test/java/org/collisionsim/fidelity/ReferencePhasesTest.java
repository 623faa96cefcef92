package org.collisionsim.fidelity;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Recorded phases written and read back, and a file that is not one. */
class ReferencePhasesTest {

    @TempDir
    Path temp;

    @Test
    void writtenPhasesReadBackWithTheCommandThatMadeThem() throws Exception {
        FlightPhases one = new FlightPhases(3.6, 21.7, List.of(75.25, 0.0, 40.5),
                List.of(new FlightPhases.Turn(9.6, 13.5), new FlightPhases.Turn(26.25, 0.25)), 1.6, 8.6, 2.4, 166.4);
        Path file = temp.resolve("p.properties");
        ReferencePhases.write(file, "collisionsim bench fidelity X --record p.properties", Map.of(1, one));
        assertThat(Files.readString(file)).contains("# Made with: collisionsim bench fidelity X --record p.properties");
        assertThat(ReferencePhases.read(file)).containsExactly(Map.entry(1, one));
    }

    @Test
    void aFileWithoutPhasesOrWithAMissingKeyIsOneLineNamingIt() throws Exception {
        Path file = temp.resolve("p.properties");
        Files.writeString(file, "# nothing\n");
        assertThatThrownBy(() -> ReferencePhases.read(file)).isInstanceOf(InputException.class)
                .hasMessageContaining(file.toString()).hasMessageContaining("no drone's phases");
        Files.writeString(file, "1.totalS=166.4\n");
        assertThatThrownBy(() -> ReferencePhases.read(file)).hasMessageContaining("drone 1: no 1.takeOffS");
    }
}
