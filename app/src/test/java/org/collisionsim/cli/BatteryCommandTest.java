package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.api.io.TempDir;

/** {@code battery DIR}: each scenario flown with and without avoidance, and the comparison written. */
class BatteryCommandTest {

    @TempDir
    Path temp;

    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void aBatteryOfOneScenarioWritesTheTableAndTheJson() throws Exception {
        Path dir = temp.resolve("battery");
        Cli.copyScenario("1-perpendicular", dir);
        Path out = temp.resolve("out");

        Cli.Result r = Cli.execute("battery", dir.toString(), "--protocol-config",
                Cli.protocolConfig(temp).toString(), "--out", out.toString());

        assertThat(r.exit()).as(r.err()).isZero();
        List<String> table = Files.readAllLines(out.resolve("battery.txt"));
        assertThat(table).hasSize(3);
        assertThat(table.get(0)).startsWith("scenario").contains("normal", "avoiding", "total w/", "total w/o",
                "delta");
        assertThat(table.get(1)).startsWith("1-perpendicular").contains("completed");
        assertThat(table.get(2)).startsWith("1-perpendicular");

        JsonNode root = new ObjectMapper().readTree(out.resolve("battery.json").toFile());
        List<String> keys = new ArrayList<>();
        root.fieldNames().forEachRemaining(keys::add);
        assertThat(keys).containsExactly("runsPerScenario", "scenarios", "missing");
        assertThat(root.get("missing")).isEmpty();
        assertThat(root.get("scenarios")).hasSize(1);
        JsonNode scenario = root.get("scenarios").get(0);
        List<String> scenarioFields = new ArrayList<>();
        scenario.fieldNames().forEachRemaining(scenarioFields::add);
        assertThat(scenarioFields).containsExactly("name", "seeds", "statistics");
        assertThat(scenario.get("name").asText()).isEqualTo("1-perpendicular");
        assertThat(scenario.get("seeds")).hasSize(1);
        JsonNode s = scenario.get("seeds").get(0);
        List<String> fields = new ArrayList<>();
        s.fieldNames().forEachRemaining(fields::add);
        assertThat(fields).containsExactly("seed", "withAvoidance", "withoutAvoidance", "deltaS");
        assertThat(s.get("seed").asLong()).isEqualTo(1);
        JsonNode with = s.get("withAvoidance");
        JsonNode without = s.get("withoutAvoidance");
        assertThat(with.get("protocol").asText()).isEqualTo("thesis");
        assertThat(without.get("protocol").asText()).isEqualTo("none");
        assertThat(with.get("outcome").asText()).isEqualTo("completed");
        assertThat(without.get("outcome").asText()).isEqualTo("completed");
        // without avoidance collisions are only recorded; 1-perpendicular passes at some 27 m
        assertThat(without.get("configuration").get("collisions").asText()).isEqualTo("record");
        assertThat(without.get("collisions")).isEmpty();
        for (int i = 0; i < 2; i++) {
            String id = Integer.toString(i + 1);
            double expected = with.get("drones").get(i).get("flightTimeS").asDouble()
                    - without.get("drones").get(i).get("flightTimeS").asDouble();
            assertThat(s.get("deltaS").get(id).asDouble()).isCloseTo(expected, within(0.002));
            assertThat(without.get("drones").get(i).get("flightTimeS").asDouble()).isBetween(160.0, 175.0);
        }
        assertThat(out.resolve("1-perpendicular").resolve("with-avoidance").resolve("summary.json")).exists();
        assertThat(out.resolve("1-perpendicular").resolve("without-avoidance").resolve("summary.json")).exists();
        assertThat(out.resolve("plan.json")).exists();
        assertThat(Files.readAllLines(out.resolve("battery.log"))).hasSize(2);
        assertThat(out.resolve("1-perpendicular").resolve("with-avoidance").resolve("run.log")).content()
                .contains("phase: test in progress");
    }

    @Test
    void aFolderWithoutScenariosIsBadInput() throws Exception {
        Path empty = Files.createDirectories(temp.resolve("empty"));
        Cli.Result r = Cli.execute("battery", empty.toString(), "--out", temp.resolve("out").toString());

        assertThat(r.exit()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(r.errLines()).hasSize(1);
        assertThat(r.errLines().get(0)).contains(empty.toString(), "no scenario");
        assertThat(temp.resolve("out")).doesNotExist();
    }

    @Test
    void runsAtOnceCannotShareOneFixedPort() throws Exception {
        Cli.Result r = Cli.execute("battery", Cli.THESIS.toString(), "--port", "14570", "--jobs", "2", "--out",
                temp.resolve("out").toString());

        assertThat(r.exit()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(r.errLines()).containsExactly("collisionsim: --port 14570: runs at once cannot share one port; "
                + "give --jobs 1 or --port 0");
        assertThat(temp.resolve("out")).doesNotExist();
    }
}
