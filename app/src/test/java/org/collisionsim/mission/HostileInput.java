package org.collisionsim.mission;

import org.collisionsim.api.InputException;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * What the fuzz tests of the file readers share: one scratch file per test instance that every input is written
 * to, and the contract of a reader failure (an {@link InputException} whose message is one line naming the file).
 * Anything else a reader throws escapes and is a finding.
 */
public final class HostileInput {

    /** A reader of one file. */
    @FunctionalInterface
    public interface Reader {
        void read(Path file) throws InputException;
    }

    private final Path file;

    /** @param fileName the name readers see (some pick the format, or name missions, from it) */
    public HostileInput(String fileName) {
        try {
            Path dir = Files.createTempDirectory("collisionsim-fuzz");
            dir.toFile().deleteOnExit();
            file = dir.resolve(fileName);
            file.toFile().deleteOnExit();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Writes the input and reads it: success, or the one-line InputException naming the file. */
    public void check(byte[] content, Reader reader) {
        try {
            Files.write(file, content);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        try {
            reader.read(file);
        } catch (InputException e) {
            assertThat(e.getMessage()).startsWith(file.toString()).doesNotContain("\n", "\r");
            assertThat(e.file()).isEqualTo(file);
        }
    }
}
