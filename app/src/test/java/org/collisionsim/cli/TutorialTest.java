package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assumptions.assumeThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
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

    private static final Path DOC = Tutorials.DOC;
    private static final Path PROJECT = Path.of("examples", "neighbours");
    /** Where the tutorial's reader has the jar: the project copied beside the simulator. */
    private static final String READERS_JAR = "../neighbours/target/neighbours-1.0.jar";

    @TempDir
    Path temp;

    @Test
    void theTutorialsFilesAreTheExampleProjectsFiles() throws Exception {
        String doc = Files.readString(DOC);
        assertThat(Tutorials.block(doc, "xml", "<artifactId>neighbours</artifactId>"))
                .isEqualTo(Files.readString(PROJECT.resolve("pom.xml")));
        Path src = PROJECT.resolve("src/main/java/lab/neighbours");
        assertThat(Tutorials.block(doc, "java", "class NeighboursFactory"))
                .isEqualTo(Files.readString(src.resolve("NeighboursFactory.java")));
        assertThat(Tutorials.block(doc, "java", "final class Neighbours implements"))
                .isEqualTo(Files.readString(src.resolve("Neighbours.java")));
        String service = "META-INF/services/org.collisionsim.api.ProtocolFactory";
        assertThat(doc).contains("`src/main/resources/" + service + "` names your factory");
        assertThat(Tutorials.block(doc, "", "lab.neighbours.NeighboursFactory"))
                .isEqualTo(Files.readString(PROJECT.resolve("src/main/resources/" + service)));
    }

    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void whatTheTutorialSaysItPrintsIsWhatItPrints() throws Exception {
        Path jar = PROJECT.resolve("target/neighbours-1.0.jar");
        // the build of the whole project makes it (examples/neighbours comes before app); `-pl app` alone does not
        assumeThat(jar).as("the example's jar (./mvnw verify from the top folder builds it)").isRegularFile();
        String doc = Files.readString(DOC);

        Tutorials.Out listed = Tutorials.run("protocols", "--protocol-jar", jar.toString());
        assertThat(listed.exit()).isZero();
        String expected = Tutorials.block(doc, "", "neighbours - Broadcasts positions");
        assertThat(Tutorials.listing(listed.out().replace(jar.toString(), READERS_JAR), "neighbours"))
                .isEqualTo(expected);

        Path out = temp.resolve("neighbours");
        Tutorials.Out flown = Tutorials.run("run", "missions/thesis/1-perpendicular", "--protocol", "neighbours",
                "--protocol-jar", jar.toString(), "--out", out.toString());
        assertThat(flown.exit()).as(flown.err()).isZero();
        String summary = Files.readString(out.resolve("summary.txt"));
        String droneOne = Tutorials.block(doc, "", "Drone 1 (10.0 m/s): flight time");
        assertThat(summary).contains(droneOne);
        Matcher logged = Pattern.compile("The log shows its lines \\(`(\\[ *[0-9.]+ s\\] drone 1: another drone is near)`")
                .matcher(doc);
        assertThat(logged.find()).as("the tutorial quotes a log line").isTrue();
        assertThat(flown.out()).contains(logged.group(1));

        JsonNode d1 = new ObjectMapper().readTree(out.resolve("summary.json").toFile()).get("drones").get(0);
        String json = String.format(Locale.ROOT, "`\"stateTimesS\": {\"NORMAL\": %s, \"NEAR\": %s}, ..., \"counters\": "
                        + "{\"encounters\": %d, \"hellosSent\": %d}`", d1.get("stateTimesS").get("NORMAL").asText(),
                d1.get("stateTimesS").get("NEAR").asText(),
                d1.get("counters").get("encounters").asLong(), d1.get("counters").get("hellosSent").asLong());
        assertThat(doc).contains("summary.json, per drone:\n" + json);
    }
}
