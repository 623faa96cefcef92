package org.collisionsim.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.collisionsim.api.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A results folder that cannot be written is found before the flight; a file that fails after it is named. */
class ResultsFolderTest {

    @TempDir
    Path temp;

    private static RunResult oneDrone() {
        return Results.run("on", "completed", null, List.of(Results.drone(1, 100, Results.states(100, 0, 0, 0),
                List.of(new TrackSample(1, 39.48, -0.35, 5, 726_000, 4_373_000, 10, 90, "AUTO", true, 1)))),
                List.of(), 30);
    }

    @Test
    void aFolderThatCannotBeCreatedIsOneLineNamingIt() throws IOException {
        Path file = Files.writeString(temp.resolve("a-file"), "not a folder");
        Path out = file.resolve("results");  // even root cannot make a folder inside a file
        assertThatThrownBy(() -> ReportWriter.checkWritable(out)).isInstanceOf(InputException.class)
                .hasMessageStartingWith(out + ": results folder cannot be created or written: ")
                .hasMessageNotContaining("\n").hasMessageNotContaining("Exception");
    }

    @Test
    void aWritableFolderIsLeftEmpty() throws Exception {
        Path out = temp.resolve("new").resolve("out");
        ReportWriter.checkWritable(out);
        try (Stream<Path> s = Files.list(out)) {
            assertThat(s).isEmpty();
        }
    }

    @Test
    void aFileThatCannotBeWrittenIsNamedAndTheOthersAreWrittenWhole() throws Exception {
        Path out = temp.resolve("out");
        Files.createDirectories(out.resolve("summary.json").resolve("in-the-way")); // a folder where the file goes

        assertThatThrownBy(() -> new ReportWriter().write(oneDrone(), out)).isInstanceOf(IOException.class)
                .hasMessageStartingWith("cannot write " + out.resolve("summary.json") + ": ")
                .hasMessageNotContaining("drone-1.csv").hasMessageNotContaining("summary.txt");

        assertThat(Files.readAllLines(out.resolve("drone-1.csv"))).hasSize(2);
        assertThat(out.resolve("summary.txt")).content().contains("Configuration");
        try (Stream<Path> s = Files.list(out)) {
            assertThat(s.map(p -> p.getFileName().toString())).noneMatch(n -> n.endsWith(".tmp"));
        }
    }

    @Test
    void aWriteThatFailsHalfWayLeavesNeitherAHalfFileNorATemporary() throws Exception {
        Path out = temp.resolve("out");
        new ReportWriter().write(oneDrone(), out);
        String before = Files.readString(out.resolve("summary.json"));
        // the disk fills up after 10 bytes of the new summary.json
        assertThatThrownBy(() -> AtomicFiles.write(out.resolve("summary.json"), w -> {
            w.write("{\"scenario");
            w.flush();
            throw new IOException("No space left on device");
        })).hasMessage("No space left on device");

        assertThat(out.resolve("summary.json")).hasContent(before);
        assertThat(new ObjectMapper().readTree(out.resolve("summary.json").toFile()).get("outcome").asText())
                .isEqualTo("completed");
        try (Stream<Path> s = Files.list(out)) {
            assertThat(s.map(p -> p.getFileName().toString())).containsExactlyInAnyOrder("summary.json",
                    "summary.txt", "drone-1.csv", "plots", "tracks.kml");
        }
    }
}
