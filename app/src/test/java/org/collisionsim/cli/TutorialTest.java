package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assumptions.assumeThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * docs/protocols.md's tutorial is the shipped project examples/neighbours: its files are the project's files, and
 * what it says the commands print is what they print with the jar the build made of that project.
 */
class TutorialTest {

    private static final Path DOC = Path.of("docs", "protocols.md");
    private static final Path PROJECT = Path.of("examples", "neighbours");
    /** Where the tutorial's reader has the jar: the project copied beside the simulator. */
    private static final String READERS_JAR = "../neighbours/target/neighbours-1.0.jar";

    @TempDir
    Path temp;

    @Test
    void theTutorialsFilesAreTheExampleProjectsFiles() throws Exception {
        String doc = Files.readString(DOC);
        assertThat(block(doc, "xml", "<artifactId>neighbours</artifactId>"))
                .isEqualTo(Files.readString(PROJECT.resolve("pom.xml")));
        Path src = PROJECT.resolve("src/main/java/lab/neighbours");
        assertThat(block(doc, "java", "class NeighboursFactory"))
                .isEqualTo(Files.readString(src.resolve("NeighboursFactory.java")));
        assertThat(block(doc, "java", "final class Neighbours implements"))
                .isEqualTo(Files.readString(src.resolve("Neighbours.java")));
        String service = "META-INF/services/org.collisionsim.api.ProtocolFactory";
        assertThat(doc).contains("`src/main/resources/" + service + "` names your factory");
        assertThat(block(doc, "", "lab.neighbours.NeighboursFactory"))
                .isEqualTo(Files.readString(PROJECT.resolve("src/main/resources/" + service)));
    }

    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void whatTheTutorialSaysItPrintsIsWhatItPrints() throws Exception {
        Path jar = PROJECT.resolve("target/neighbours-1.0.jar");
        // the build of the whole project makes it (examples/neighbours comes before app); `-pl app` alone does not
        assumeThat(jar).as("the example's jar (./mvnw verify from the top folder builds it)").isRegularFile();
        String doc = Files.readString(DOC);

        Out listed = run("protocols", "--protocol-jar", jar.toString());
        assertThat(listed.exit).isZero();
        String expected = block(doc, "", "neighbours - Broadcasts positions");
        List<String> printed = new ArrayList<>();
        boolean in = false;
        for (String line : listed.out.replace(jar.toString(), READERS_JAR).lines().toList()) {
            in = line.startsWith("neighbours - ") || in && line.startsWith("    ");
            if (in) {
                printed.add(line);
            }
        }
        assertThat(String.join("\n", printed) + "\n").isEqualTo(expected);

        Path out = temp.resolve("neighbours");
        Out flown = run("run", "missions/thesis/1-perpendicular", "--protocol", "neighbours", "--protocol-jar",
                jar.toString(), "--out", out.toString());
        assertThat(flown.exit).as(flown.err).isZero();
        String summary = Files.readString(out.resolve("summary.txt"));
        String droneOne = block(doc, "", "Drone 1 (10.0 m/s): flight time");
        assertThat(summary).contains(droneOne);
        Matcher logged = Pattern.compile("The log shows its lines \\(`(\\[ *[0-9.]+ s\\] drone 1: another drone is near)`")
                .matcher(doc);
        assertThat(logged.find()).as("the tutorial quotes a log line").isTrue();
        assertThat(flown.out).contains(logged.group(1));

        JsonNode d1 = new ObjectMapper().readTree(out.resolve("summary.json").toFile()).get("drones").get(0);
        String json = String.format(Locale.ROOT, "`\"stateTimesS\": {\"NORMAL\": %s, \"NEAR\": %s}, ..., \"counters\": "
                        + "{\"encounters\": %d, \"hellosSent\": %d}`", d1.get("stateTimesS").get("NORMAL").asText(),
                d1.get("stateTimesS").get("NEAR").asText(),
                d1.get("counters").get("encounters").asLong(), d1.get("counters").get("hellosSent").asLong());
        assertThat(doc).contains("summary.json, per drone:\n" + json);
    }

    private record Out(int exit, String out, String err) {
    }

    /** The command's exit code, standard output (where the commands print, as a terminal shows) and errors. */
    private static Out run(String... args) {
        StringWriter err = new StringWriter();
        ByteArrayOutputStream buffer = new ByteArrayOutputStream();
        int exit;
        synchronized (System.class) {
            PrintStream stdout = System.out;
            System.setOut(new PrintStream(buffer, true, StandardCharsets.UTF_8));
            try (PrintWriter o = new PrintWriter(System.out, true); PrintWriter e = new PrintWriter(err, true)) {
                exit = Main.execute(o, e, args);
            } finally {
                System.setOut(stdout);
            }
        }
        return new Out(exit, buffer.toString(StandardCharsets.UTF_8), err.toString());
    }

    /** The fenced block of the given language ("" for none) whose text contains {@code marker}. */
    private static String block(String doc, String language, String marker) {
        String lang = null;
        StringBuilder text = new StringBuilder();
        for (String line : doc.split("\n", -1)) {
            if (line.startsWith("```")) {
                if (lang == null) {
                    lang = line.substring(3).strip();
                    text.setLength(0);
                } else {
                    if (lang.equals(language) && text.indexOf(marker) >= 0) {
                        return text.toString();
                    }
                    lang = null;
                }
            } else if (lang != null) {
                text.append(line).append('\n');
            }
        }
        throw new AssertionError("no ```" + language + " block with '" + marker + "' in " + DOC);
    }
}
