package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assumptions.assumeThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * docs/protocols.md's chapter 2 is the shipped project examples/altitude-layers: its files are the project's files,
 * its commands run as they are written (the reader's folders beside the simulator mapped to the build's), and what it
 * quotes of their output is what they print.
 */
class TutorialChapterTwoTest {

    private static final Path PROJECT = AltitudeLayersTest.PROJECT;
    /** Where the chapter's reader has the project, and the battery's scenarios: beside the simulator. */
    private static final String READERS_PROJECT = "../altitude-layers/";
    private static final String READERS_SCENARIOS = "../layers-scenarios";
    private static final String SERVICE = "META-INF/services/org.collisionsim.api.ProtocolFactory";

    @TempDir
    Path temp;

    @Test
    void theChaptersFilesAreTheProjectsFiles() throws Exception {
        String chapter = chapter();
        // the pom is chapter 1's, but for its name
        assertThat(chapter).contains("Its `pom.xml` is chapter 1's with `<artifactId>altitude-layers</artifactId>`");
        assertThat(Files.readString(PROJECT.resolve("pom.xml"))).isEqualTo(Files.readString(
                Path.of("examples", "neighbours", "pom.xml")).replace("<artifactId>neighbours</artifactId>",
                "<artifactId>altitude-layers</artifactId>"));
        assertThat(chapter).contains("`src/main/resources/" + SERVICE + "` names its factory");
        assertThat(Tutorials.block(chapter, "", "lab.layers.AltitudeLayersFactory"))
                .isEqualTo(Files.readString(PROJECT.resolve("src/main/resources/" + SERVICE)));
        Path src = PROJECT.resolve("src/main/java/lab/layers");
        assertThat(Tutorials.block(chapter, "java", "class AltitudeLayersFactory"))
                .isEqualTo(Files.readString(src.resolve("AltitudeLayersFactory.java")));
        assertThat(Tutorials.block(chapter, "java", "final class AltitudeLayers implements"))
                .isEqualTo(Files.readString(src.resolve("AltitudeLayers.java")));
        assertThat(Tutorials.block(chapter, "properties", "layers.climbWithinM = 100"))
                .isEqualTo(Files.readString(PROJECT.resolve("layers.properties")));
        assertThat(Tutorials.block(chapter, "properties", "layers.climbWithinM = 200"))
                .isEqualTo(Files.readString(PROJECT.resolve("converging.properties")));
    }

    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void theChaptersCommandsPrintWhatItSays() throws Exception {
        assumeThat(AltitudeLayersTest.JAR).as("the example's jar (./mvnw verify from the top folder builds it)")
                .isRegularFile();
        String chapter = chapter();
        Path scenarios = temp.resolve("layers-scenarios");
        Map<String, Tutorials.Out> printed = new LinkedHashMap<>();
        List<String> lines = commandLines(chapter);
        // the reader's copy of the project, which the test takes where the build made it
        assertThat(lines).startsWith("cp -r examples/altitude-layers ../altitude-layers",
                "cp -r .mvn mvnw ../altitude-layers/");
        for (String line : lines) {
            List<String> words = List.of(line.split(" +"));
            if (line.startsWith("cp -r missions/")) {
                for (String scenario : words.subList(2, words.size() - 1)) {
                    Cli.copyScenario(Path.of(scenario), scenarios);
                }
            } else if (line.startsWith("./collisionsim ")) {
                List<String> args = readersArgs(words.subList(1, words.size()), scenarios);
                Tutorials.Out out = Tutorials.run(args.toArray(String[]::new));
                assertThat(out.exit()).as(line + "\n" + out.err()).isZero();
                printed.put(words.get(1) + (args.contains("--out") ? " " + words.get(words.indexOf("--out") + 1) : ""),
                        out);
            }
        }
        assertThat(printed.keySet()).containsExactly("protocols", "run results/layers-head-on",
                "run results/layers-compass", "battery results/layers-battery");

        String listed = printed.get("protocols").out().replace(AltitudeLayersTest.JAR.toString(),
                READERS_PROJECT + "target/altitude-layers-1.0.jar");
        assertThat(Tutorials.listing(listed, "altitude-layers"))
                .isEqualTo(Tutorials.block(chapter, "", "altitude-layers - Vertical separation"));

        Matcher logged = Pattern.compile("`(\\[ *[0-9.]+ s\\] drone [0-9]+: [^`]*)`").matcher(chapter);
        List<String> quoted = new ArrayList<>();
        while (logged.find()) {
            quoted.add(logged.group(1));
        }
        assertThat(quoted).as("the log lines the chapter quotes").hasSize(2);
        assertThat(printed.get("run results/layers-head-on").out()).contains(quoted);

        assertThat(Files.readString(temp.resolve("results/layers-head-on/summary.txt")))
                .contains(Tutorials.block(chapter, "", "scenario:            2-head-on"));
        assertThat(Files.readString(temp.resolve("results/layers-compass/summary.txt")))
                .contains(Tutorials.block(chapter, "", "scenario:            4-compass"));
        assertThat(Files.readString(temp.resolve("results/layers-battery/battery.txt")))
                .isEqualTo(Tutorials.block(chapter, "", "scenario               drone   normal"));
    }

    private static String chapter() throws IOException {
        String doc = Files.readString(Tutorials.DOC);
        int at = doc.indexOf("\n## Chapter 2: vertical separation with the 3-D orders\n");
        assertThat(at).as("chapter 2 in " + Tutorials.DOC).isPositive();
        return doc.substring(at);
    }

    /** The lines of the chapter's blocks that are commands, in order, a line continued with '\' joined to the next. */
    private static List<String> commandLines(String chapter) {
        List<String> lines = new ArrayList<>();
        boolean in = false;
        StringBuilder line = new StringBuilder();
        for (String l : chapter.split("\n", -1)) {
            if (l.startsWith("```")) {
                in = !in;
            } else if (in && (line.length() > 0 || l.startsWith("./collisionsim ") || l.startsWith("cp -r "))) {
                line.append(l.strip());
                if (l.endsWith("\\")) {
                    line.setLength(line.length() - 1);
                } else {
                    lines.add(line.toString().strip());
                    line.setLength(0);
                }
            }
        }
        return lines;
    }

    /** The reader's arguments with their folders beside the simulator, and results/, mapped to the test's. */
    private List<String> readersArgs(List<String> words, Path scenarios) {
        List<String> args = new ArrayList<>();
        for (int i = 0; i < words.size(); i++) {
            String w = words.get(i);
            if (i > 0 && words.get(i - 1).equals("--out")) {
                args.add(temp.resolve(w).toString());
            } else if (w.startsWith(READERS_PROJECT)) {
                args.add(PROJECT.resolve(w.substring(READERS_PROJECT.length())).toString());
            } else if (w.equals(READERS_SCENARIOS)) {
                args.add(scenarios.toString());
            } else {
                args.add(w);
            }
        }
        return args;
    }
}
