package org.collisionsim.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.collisionsim.mission.InputAssertions.assertInputError;
import static org.collisionsim.mission.InputAssertions.write;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SpeedsReaderTest {

    @TempDir
    Path dir;

    private final SpeedsReader reader = new SpeedsReader();

    @Test
    void oneSpeedPerLineSkippingBlanksAndComments() throws Exception {
        Path f = write(dir, "speeds.txt", "# drone speeds\n10\n\n  5.5  # drone 2\n2.5e0\n");
        assertThat(reader.read(f)).containsExactly(10.0, 5.5, 2.5);
    }

    @Test
    void badSpeedsNameTheirLine() {
        Path text = write(dir, "a.txt", "10\nfast\n");
        assertInputError(() -> reader.read(text), text, 2, "speed 'fast' is not a number");

        Path comma = write(dir, "b.txt", "\n\n7,5\n");
        assertInputError(() -> reader.read(comma), comma, 3, "use a dot for decimals");

        Path nan = write(dir, "c.txt", "NaN\n");
        assertInputError(() -> reader.read(nan), nan, 1, "not a finite number");

        Path zero = write(dir, "d.txt", "1\n0\n");
        assertInputError(() -> reader.read(zero), zero, 2, "must be greater than 0");

        Path negative = write(dir, "e.txt", "-3\n");
        assertInputError(() -> reader.read(negative), negative, 1, "must be greater than 0");
    }

    @Test
    void missingFile() {
        Path f = dir.resolve("speeds.txt");
        assertInputError(() -> reader.read(f), f, 0, "file not found");
    }
}
