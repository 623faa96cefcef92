package org.collisionsim.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The thesis' results table (SPEC §9), test 1 on real SITL: normal / avoiding / total w/ / total w/o / Δt. */
class BatteryReportTest {

    @TempDir
    Path out;

    /** Drone 1: 2:59 / 0:29 / 3:28 / 2:48 / +0:40; drone 2: 2:26 / 0:24 / 2:50 / 2:32 / +0:18. */
    private static BatteryReport.Entry thesisTestOne() {
        RunResult with = Results.run("on", "completed", null, List.of(
                Results.drone(1, 208, Results.states(179, 10, 9, 10), List.of()),
                Results.drone(2, 170, Results.states(146, 0, 0, 0, 24), List.of())), List.of(), 12.34);
        RunResult without = Results.run("off", "completed", null, List.of(
                Results.drone(1, 168, Results.states(168), List.of()),
                Results.drone(2, 152, Results.states(152), List.of())), List.of(), 26.8);
        return new BatteryReport.Entry("1-perpendicular", with, without);
    }

    private static BatteryReport.Entry headOnWithCollisionWithout() {
        RunResult with = Results.run("on", "completed", null, List.of(
                Results.drone(1, 170, Results.states(150, 20), List.of()),
                Results.drone(2, 175, Results.states(175), List.of())), List.of(), 8.3, 8.3, Double.NaN);
        RunResult without = Results.run("off", "completed", null, List.of(
                Results.drone(1, 175, Results.states(175), List.of()),
                Results.drone(2, 175, Results.states(175), List.of())),
                List.of(CollisionRecord.of(1, 2, 88, 0.3, 0)), 0.3);
        return new BatteryReport.Entry("2-head-on", with, without);
    }

    @Test
    void deltaIsWithMinusWithoutPerDrone() {
        assertThat(thesisTestOne().deltaS()).containsExactly(java.util.Map.entry(1, 40.0),
                java.util.Map.entry(2, 18.0));
        assertThat(headOnWithCollisionWithout().deltaS().get(1)).isCloseTo(-5.0, within(1e-9));
    }

    @Test
    void tableHasOneRowPerScenarioAndDroneInTheThesisColumns() {
        List<String> lines = BatteryReport.table(List.of(thesisTestOne(), headOnWithCollisionWithout())).lines()
                .toList();

        assertThat(lines).hasSize(5);
        assertThat(words(lines.get(0))).containsExactly("scenario", "drone", "normal", "avoiding", "total", "w/",
                "total", "w/o", "delta", "min", "sep", "h", "sep", "v", "sep", "w/o", "sep", "outcome");
        assertThat(words(lines.get(1))).containsExactly("1-perpendicular", "1", "2:59", "0:29", "3:28", "2:48",
                "+0:40", "12.3", "m", "n/a", "n/a", "26.8", "m", "completed,", "no", "collision", "w/o");
        assertThat(words(lines.get(2))).containsExactly("1-perpendicular", "2", "2:26", "0:24", "2:50", "2:32",
                "+0:18", "12.3", "m", "n/a", "n/a", "26.8", "m", "completed,", "no", "collision", "w/o");
        assertThat(words(lines.get(3))).containsExactly("2-head-on", "1", "2:30", "0:20", "2:50", "2:55", "-0:05",
                "8.3", "m", "8.3", "m", "n/a", "0.3", "m", "completed,", "collision", "w/o");
        assertThat(words(lines.get(4)).subList(0, 7)).containsExactly("2-head-on", "2", "2:55", "0:00", "2:55",
                "2:55", "+0:00");
    }

    @Test
    void columnsLineUpUnderTheirHeadings() {
        List<String> lines = BatteryReport.table(List.of(thesisTestOne())).lines().toList();
        String header = lines.get(0);
        String row = lines.get(1);
        // numbers are right-aligned under their heading
        assertThat(endOf(row, "2:59")).isEqualTo(endOf(header, "normal"));
        assertThat(endOf(row, "0:29")).isEqualTo(endOf(header, "avoiding"));
        assertThat(endOf(row, "3:28")).isEqualTo(endOf(header, "total w/"));
        assertThat(endOf(row, "2:48")).isEqualTo(endOf(header, "total w/o"));
        assertThat(endOf(row, "+0:40")).isEqualTo(endOf(header, "delta"));
        assertThat(row.indexOf("1-perpendicular")).isZero();
    }

    @Test
    void aDroneMissingFromTheRunWithoutAvoidanceIsNotAvailable() {
        RunResult with = Results.run("on", "completed", null, List.of(
                Results.drone(1, 100, Results.states(100), List.of()),
                Results.drone(2, 100, Results.states(100), List.of())), List.of(), 10);
        RunResult without = Results.run("off", "aborted", "drone 2 did not start",
                List.of(Results.drone(1, 90, Results.states(90), List.of())), List.of(), Double.NaN);
        BatteryReport.Entry e = new BatteryReport.Entry("x", with, without);

        assertThat(e.deltaS()).containsOnlyKeys(1);
        List<String> lines = BatteryReport.table(List.of(e)).lines().toList();
        assertThat(words(lines.get(2))).containsSubsequence("n/a", "n/a");
    }

    @Test
    void writesBatteryTxtAndJsonAtomically() throws Exception {
        Files.writeString(out.resolve("battery.json"), "stale");
        new BatteryReport().write(List.of(runs(thesisTestOne()), runs(headOnWithCollisionWithout())), 1, List.of(),
                out);

        try (Stream<Path> files = Files.list(out)) {
            assertThat(files.map(p -> p.getFileName().toString())).containsExactlyInAnyOrder("battery.txt",
                    "battery.json");
        }
        assertThat(out.resolve("battery.txt")).hasContent(
                BatteryReport.table(List.of(thesisTestOne(), headOnWithCollisionWithout())).stripTrailing());

        JsonNode scenarios = new ObjectMapper().readTree(out.resolve("battery.json").toFile()).get("scenarios");
        assertThat(scenarios).hasSize(2);
        JsonNode first = scenarios.get(0).get("seeds").get(0);
        assertThat(scenarios.get(0).get("name").asText()).isEqualTo("1-perpendicular");
        assertThat(first.get("withAvoidance").get("protocol").asText()).isEqualTo("on");
        assertThat(first.get("withAvoidance").get("drones").get(0).get("flightTimeS").asDouble()).isEqualTo(208.0);
        assertThat(first.get("withoutAvoidance").get("protocol").asText()).isEqualTo("off");
        assertThat(first.get("deltaS").get("1").asDouble()).isEqualTo(40.0);
        assertThat(first.get("deltaS").get("2").asDouble()).isEqualTo(18.0);
        JsonNode second = scenarios.get(1).get("seeds").get(0);
        assertThat(second.get("withoutAvoidance").get("collisions").get(0).get("drones").get(1).asInt())
                .isEqualTo(2);
        assertThat(second.get("deltaS").get("1").asDouble()).isEqualTo(-5.0);
    }

    private static BatteryReport.ScenarioRuns runs(BatteryReport.Entry e) {
        return new BatteryReport.ScenarioRuns(e.name(), List.of(new BatteryStatistics.SeedPair(
                e.withAvoidance().seed(), e.withAvoidance(), e.withoutAvoidance())));
    }

    private static List<String> words(String line) {
        return Arrays.asList(line.trim().split("\\s+"));
    }

    private static int endOf(String line, String text) {
        int i = line.indexOf(text);
        assertThat(i).as("'%s' in '%s'", text, line).isNotNegative();
        return i + text.length();
    }
}
