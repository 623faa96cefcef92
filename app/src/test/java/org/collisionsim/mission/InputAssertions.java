package org.collisionsim.mission;

import org.collisionsim.api.InputException;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.assertj.core.api.ThrowableAssert.ThrowingCallable;

/** Shared by the reader tests: write an input file, and check that a failure names its file and line. */
final class InputAssertions {

    private InputAssertions() {
    }

    static Path write(Path dir, String name, String text) {
        try {
            Path f = dir.resolve(name);
            Files.createDirectories(f.getParent());
            Files.writeString(f, text);
            return f;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The call fails with an InputException about {@code file} at {@code line} (0: no line) saying {@code what}. */
    static void assertInputError(ThrowingCallable call, Path file, int line, String what) {
        assertThatThrownBy(call).isInstanceOfSatisfying(InputException.class, e -> {
            assertThat(e.file()).isEqualTo(file);
            assertThat(e.line()).as("line of: %s", e.getMessage()).isEqualTo(line);
            assertThat(e.getMessage())
                    .startsWith(file + (line > 0 ? ":" + line : "") + ": ")
                    .containsIgnoringCase(what)
                    .doesNotContain("\n");
        });
    }
}
