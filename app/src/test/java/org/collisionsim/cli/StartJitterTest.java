package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.api.io.TempDir;

/** {@code --start-jitter S}: each drone starts after its own seeded delay, which its flight time includes. */
@ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
class StartJitterTest {

    @TempDir
    Path temp;

    @Test
    void eachDroneStartsAfterItsSeededDelay() throws Exception {
        Path out = temp.resolve("out");
        Cli.Result r = Cli.execute("run", Cli.THESIS.resolve("1-perpendicular").toString(), "--protocol", "off",
                "--start-jitter", "30", "--seed", "3", "--out", out.toString());

        assertThat(r.exit()).as(r.err()).isZero();
        JsonNode summary = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        assertThat(summary.get("configuration").get("startJitterS").asText()).isEqualTo("30.0");
        double[] delays = Arrays.stream(summary.get("configuration").get("startDelaysS").asText().split(","))
                .mapToDouble(Double::parseDouble).toArray();
        assertThat(delays).hasSize(2);
        assertThat(Arrays.stream(delays).boxed().toList()).allSatisfy(d -> assertThat(d).isBetween(0.0, 30.0));
        assertThat(Math.abs(delays[0] - delays[1])).as("two independent draws").isGreaterThan(0.01);
        for (int i = 0; i < 2; i++) {
            // the emulator flies each 1-perpendicular mission in about 166 s from its start (as SITL does)
            assertThat(summary.get("drones").get(i).get("flightTimeS").asDouble() - delays[i])
                    .as("drone %d after its %.1f s delay", i + 1, delays[i]).isBetween(160.0, 175.0);
        }
    }
}
