package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code battery --runs N --jobs J}: seeds × {with, without} on two workers, the statistics, the histogram, the
 * log; a lost run reported as missing and flown again by {@code battery-resume}.
 */
@ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
class MonteCarloBatteryTest {

    private final ObjectMapper json = new ObjectMapper();

    @TempDir
    Path temp;

    @Test
    void twoSeedsOnTwoWorkersThenAResumedRun() throws Exception {
        Path dir = temp.resolve("battery");
        Cli.copyScenario("1-perpendicular", dir);
        Path out = temp.resolve("out");

        Cli.Result r = Cli.execute("battery", dir.toString(), "--runs", "2", "--seed", "5", "--jobs", "2",
                "--start-jitter", "4", "--protocol-config",
                Cli.protocolConfig(temp).toString(), "--out", out.toString());

        assertThat(r.exit()).as(r.err()).isZero();
        JsonNode plan = json.readTree(out.resolve("plan.json").toFile());
        assertThat(plan.get("runs")).hasSize(4);
        assertThat(plan.get("runs").findValuesAsText("seed")).containsExactly("5", "5", "6", "6");
        assertThat(Files.readAllLines(out.resolve("battery.log"))).hasSize(4)
                .allSatisfy(l -> assertThat(l).contains("1-perpendicular", "completed"));
        List<String> table = Files.readAllLines(out.resolve("battery.txt"));
        assertThat(table.get(0)).contains("drone", "pairs", "mean Δt", "sd", "95% CI", "worst");
        assertThat(words(table.get(1))).startsWith("1-perpendicular", "1", "2");
        assertThat(words(table.get(2))).startsWith("1-perpendicular", "2", "2");

        JsonNode scenario = json.readTree(out.resolve("battery.json").toFile()).get("scenarios").get(0);
        assertThat(scenario.get("seeds").findValuesAsText("seed")).contains("5", "6");
        JsonNode stats = scenario.get("statistics");
        assertThat(stats.get("seeds").asInt()).isEqualTo(2);
        JsonNode drone1 = stats.get("drones").get(0);
        assertThat(drone1.get("pairs").asInt()).isEqualTo(2);
        assertThat(drone1.get("worstSeed").asLong()).isIn(5L, 6L);
        // with start jitter 1-perpendicular's drones may meet a risk (as the thesis' did) or not: Δt varies
        double mean = (scenario.get("seeds").get(0).get("deltaS").get("1").asDouble()
                + scenario.get("seeds").get(1).get("deltaS").get("1").asDouble()) / 2;
        assertThat(drone1.get("meanS").asDouble()).isCloseTo(mean, within(0.002));
        assertThat(stats.get("collisionsWithout").get("runs").asInt()).isEqualTo(2);
        // each run's configuration has its seeded start delays, the same with and without avoidance
        JsonNode seed5 = scenario.get("seeds").get(0);
        assertThat(seed5.get("withAvoidance").get("configuration").get("startDelaysS").asText())
                .isEqualTo(seed5.get("withoutAvoidance").get("configuration").get("startDelaysS").asText());
        byte[] png = Files.readAllBytes(out.resolve("1-perpendicular").resolve("delta-histogram.png"));
        assertThat(Arrays.copyOf(png, 4)).containsExactly(0x89, 'P', 'N', 'G');

        // a run lost (its node died): reported as missing, then flown again alone
        Path lost = out.resolve("1-perpendicular/seed-6/without-avoidance/summary.json");
        Files.delete(lost);
        Cli.Result report = Cli.execute("battery-report", out.toString());
        assertThat(report.exit()).as(report.err()).isZero();
        assertThat(json.readTree(out.resolve("battery.json").toFile()).get("missing").get(0).asText())
                .isEqualTo("#3 1-perpendicular seed 6 without avoidance");
        assertThat(Files.readString(out.resolve("battery.txt"))).contains("1 runs of the plan have no results yet");

        Cli.Result resumed = Cli.execute("battery-resume", out.toString(), "--jobs", "1");
        assertThat(resumed.exit()).as(resumed.err()).isZero();
        assertThat(lost).exists();
        assertThat(Files.readAllLines(out.resolve("battery.log"))).hasSize(5).last().asString()
                .contains("#3 1-perpendicular seed 6 without avoidance");
        assertThat(json.readTree(out.resolve("battery.json").toFile()).get("missing")).isEmpty();

        // a run aborted (say, a drone lost on a loaded machine): --retry-aborted flies it again
        Path abortedRun = out.resolve("1-perpendicular/seed-5/with-avoidance/summary.json");
        Files.writeString(abortedRun, Files.readString(abortedRun).replace("\"outcome\" : \"completed\"",
                "\"outcome\" : \"aborted\""));
        Cli.Result retried = Cli.execute("battery-resume", out.toString(), "--retry-aborted", "--jobs", "1");
        assertThat(retried.exit()).as(retried.err()).isZero();
        assertThat(abortedRun).content().contains("\"outcome\" : \"completed\"");
        assertThat(Files.readAllLines(out.resolve("battery.log"))).hasSize(6).last().asString()
                .contains("#0 1-perpendicular seed 5 with avoidance");
    }

    @Test
    void badExecutorOptionsAreOneLineAndWriteNothing() throws Exception {
        Path dir = temp.resolve("battery");
        Cli.copyScenario("1-perpendicular", dir);
        for (String[] bad : List.of(new String[] {"--runs", "0"}, new String[] {"--jobs", "0"},
                new String[] {"--executor", "pbs"}, new String[] {"--start-jitter", "-1"},
                new String[] {"--wind", "5"}, new String[] {"--wind", "5,400"},
                new String[] {"--array-size", "0"})) {
            Path out = temp.resolve("out-" + bad[0].substring(2) + bad[1]);
            String[] args = {"battery", dir.toString(), bad[0], bad[1], "--out", out.toString()};
            Cli.Result r = Cli.execute(args);
            assertThat(r.exit()).as(String.join(" ", bad)).isEqualTo(Main.EXIT_BAD_INPUT);
            assertThat(r.errLines()).as(r.err()).hasSize(1);
            assertThat(r.errLines().get(0)).contains(bad[0]);
            assertThat(out).doesNotExist();
        }
    }

    private static List<String> words(String line) {
        return Arrays.asList(line.trim().split("\\s+"));
    }
}
