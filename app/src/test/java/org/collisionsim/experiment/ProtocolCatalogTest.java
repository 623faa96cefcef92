package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.collisionsim.api.InputException;
import org.collisionsim.api.ProtocolFactory;
import org.collisionsim.cli.PluginJars;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Where plug-ins come from: a broken jar of the protocols folder is skipped with one warning (and named when the
 * protocol asked for is nowhere), one named on its own is refused; names are unique, in plain words.
 */
class ProtocolCatalogTest {

    @TempDir
    Path temp;

    /** A jar with one plug-in of that name. */
    private Path plugin(String name) throws Exception {
        String className = "P" + name.replace("-", "");
        return PluginJars.build(temp.resolve("build-" + name), "lab", className, """
                package lab;

                import java.nio.file.Path;
                import java.util.List;
                import java.util.Map;
                import org.collisionsim.api.*;

                public final class CLASS implements ProtocolFactory {
                    public String name() { return "NAME"; }
                    public String description() { return "Does nothing"; }
                    public List<Parameter> parameters() { return List.of(); }
                    public Protocol configure(Path file) {
                        return new ConfiguredProtocol("NAME", Map.of(), false, drone -> until -> DroneStats.NONE);
                    }
                }
                """.replace("CLASS", className).replace("NAME", name));
    }

    private Path broken(Path folder) throws Exception {
        Path jar = Files.createDirectories(folder).resolve("broken.jar");
        Files.writeString(jar, "not a jar");
        return jar;
    }

    @Test
    void aBrokenJarOfTheFolderIsSkippedWithOneWarning() throws Exception {
        Path folder = temp.resolve("protocols");
        Path broken = broken(folder);
        Files.copy(plugin("quiet"), folder.resolve("quiet.jar"));

        ProtocolCatalog catalog = ProtocolCatalog.load(new PluginSources(folder, List.of()));

        assertThat(catalog.factories()).extracting(ProtocolFactory::name).contains("quiet", "thesis", "none");
        assertThat(catalog.warnings()).singleElement().asString().startsWith(broken + ": not a readable jar: ")
                .endsWith("; skipped (a jar of the protocols folder)");
        assertThat(catalog.jars()).containsExactly(folder.resolve("quiet.jar"));
        assertThatThrownBy(() -> catalog.find("loud")).isInstanceOf(InputException.class)
                .hasMessageStartingWith("--protocol: unknown protocol 'loud' (known: ")
                .hasMessageContaining("; not loaded: " + broken + ": not a readable jar: ");
    }

    @Test
    void aBrokenJarNamedOnItsOwnIsRefused() throws Exception {
        Path broken = broken(temp.resolve("elsewhere"));
        assertThatThrownBy(() -> ProtocolCatalog.load(PluginSources.only(List.of(broken))))
                .isInstanceOf(InputException.class).hasMessageStartingWith(broken + ": not a readable jar: ")
                .hasMessageNotContaining("skipped");
    }

    @Test
    void aNameIsTakenOnceInPlainWords() throws Exception {
        Path thesis = plugin("thesis");
        assertThatThrownBy(() -> ProtocolCatalog.load(PluginSources.only(List.of(thesis))))
                .hasMessage(thesis + ": a protocol named 'thesis' is already built in");
        Path quiet = plugin("quiet");
        Path again = Files.copy(quiet, temp.resolve("again.jar"));
        assertThatThrownBy(() -> ProtocolCatalog.load(PluginSources.only(List.of(quiet, again))))
                .hasMessage(again + ": a protocol named 'quiet' is already in " + quiet);
    }

    /** A jar named on its own wins over the folder's: the same file is loaded once, another is skipped. */
    @Test
    void aJarNamedOnItsOwnComesBeforeTheFolders() throws Exception {
        Path folder = Files.createDirectories(temp.resolve("protocols"));
        Path quiet = Files.copy(plugin("quiet"), folder.resolve("quiet.jar"));
        ProtocolCatalog same = ProtocolCatalog.load(new PluginSources(folder, List.of(quiet)));
        assertThat(same.warnings()).isEmpty();
        assertThat(same.jars()).containsExactly(quiet);

        Path mine = plugin("quiet");
        ProtocolCatalog other = ProtocolCatalog.load(new PluginSources(folder, List.of(mine)));
        assertThat(other.origin(other.find("quiet"))).isEqualTo(mine.toString());
        assertThat(other.warnings()).containsExactly(quiet + ": a protocol named 'quiet' is already in " + mine
                + "; skipped (a jar of the protocols folder)");
    }
}
