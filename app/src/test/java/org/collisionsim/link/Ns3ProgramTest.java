package org.collisionsim.link;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import org.collisionsim.api.InputException;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/** The ns-3 program is built where it is missing, and only then. */
@Tag("ns3")
@ResourceLock(Ns3ProcessTest.NS3_CHILDREN)
class Ns3ProgramTest {

    @Test
    void aMissingBinaryIsBuiltFromTheSourcesOnceAndThenKept(@TempDir Path home) throws Exception {
        Assumptions.assumeTrue(Ns3Program.installed(), "ns-3 is not installed");
        Files.createDirectories(home.resolve("ns3"));
        for (String f : new String[] {"Makefile", "radio-lockstep.cc"}) {
            Files.copy(Path.of("ns3", f), home.resolve("ns3").resolve(f));
        }
        Path binary = Ns3Program.ready(home);
        assertThat(binary).isEqualTo(home.resolve("target/ns3/radio-lockstep").toAbsolutePath()).isExecutable();
        Ns3Process.start(binary, Ns3Settings.read(null), 2, 1, 0).close();

        FileTime built = FileTime.fromMillis(Files.getLastModifiedTime(binary).toMillis() - 60_000);
        Files.setLastModifiedTime(binary, built); // still newer than the sources: nothing to rebuild
        Files.setLastModifiedTime(home.resolve("ns3/Makefile"), FileTime.fromMillis(built.toMillis() - 60_000));
        Files.setLastModifiedTime(home.resolve("ns3/radio-lockstep.cc"), FileTime.fromMillis(built.toMillis() - 60_000));
        assertThat(Ns3Program.ready(home)).isEqualTo(binary);
        assertThat(Files.getLastModifiedTime(binary)).isEqualTo(built);
    }

    @Test
    void withoutItsSourcesTheLinkIsRefused(@TempDir Path home) {
        assertThatThrownBy(() -> Ns3Program.ready(home)).isInstanceOf(InputException.class)
                .hasMessageStartingWith("--link ns3: the ns-3 program's sources are not in ");
    }
}
