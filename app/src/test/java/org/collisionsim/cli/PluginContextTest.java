package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * What API 1.1.0 added to a drone's context, through a real plug-in jar on real runs: the drone count and the planned
 * speed, random numbers that repeat with the seed, a result file of its own in the results folder, the landed hook,
 * and boolean and choice parameters checked like the others.
 */
class PluginContextTest {

    /** Writes what it learnt into its result file when the test ends. */
    private static final String SOURCE = """
            package lab;

            import java.io.IOException;
            import java.io.UncheckedIOException;
            import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
            import java.nio.file.Path;
            import java.util.List;
            import java.util.Map;
            import org.collisionsim.api.*;

            public final class Facts implements ProtocolFactory {
                static final List<Parameter> PARAMETERS = List.of(
                        Parameter.flag("facts.draw", true, "Whether to draw random numbers"),
                        Parameter.choice("facts.mood", "calm", List.of("calm", "brisk"), "How it feels"));

                public String name() { return "facts"; }
                public String description() { return "Writes what its context tells"; }
                public List<Parameter> parameters() { return PARAMETERS; }

                public Protocol configure(Path file) throws InputException {
                    ParameterValues v = Parameters.load(file, PARAMETERS);
                    return new ConfiguredProtocol("facts", v.asMap(), false, drone -> new DroneProtocol() {
                        long landedAt = -1;

                        public void landed() { landedAt = drone.nowNanos(); }

                        public void testFinished() {
                            StringBuilder sb = new StringBuilder();
                            sb.append("drones=").append(drone.droneCount()).append('\\n');
                            sb.append("speedMps=").append(drone.plannedSpeedMps()).append('\\n');
                            sb.append("mood=").append(v.text("facts.mood")).append('\\n');
                            sb.append("landed=").append(landedAt > drone.testStartNanos()).append('\\n');
                            if (v.flag("facts.draw")) {
                                sb.append("draws=").append(drone.random().nextLong()).append(',')
                                        .append(drone.random().nextLong()).append('\\n');
                            }
                            try {
                                Files.writeString(drone.resultFile("facts.txt"), sb);
                            } catch (IOException e) {
                                throw new UncheckedIOException(e);
                            }
                        }

                        public DroneStats stats(long untilNanos) {
                            return new DroneStats(Map.of(), Map.of(), Map.of("landedAtS", landedAt / 1e9));
                        }
                    });
                }
            }
            """;

    /**
     * Drone 1 whispers to the last drone every second, the others broadcast (a drone the medium has never heard is
     * nowhere, and hears nothing); every drone counts what it hears from drone 1.
     */
    private static final String WHISPER = """
            package lab;

            import java.nio.ByteBuffer;
            import java.nio.file.Path;
            import java.time.Duration;
            import java.util.List;
            import java.util.Map;
            import org.collisionsim.api.*;

            public final class Whisper implements ProtocolFactory {
                public String name() { return "whisper"; }
                public String description() { return "Drone 1 talks to the last drone alone"; }
                public List<Parameter> parameters() { return List.of(); }

                public Protocol configure(Path file) throws InputException {
                    Parameters.load(file, List.of());
                    return new ConfiguredProtocol("whisper", Map.of(), false, drone -> new DroneProtocol() {
                        long whispered, heardFromOne;

                        public void testStarted() {
                            drone.every(Duration.ofSeconds(1), () -> {
                                if (drone.droneId() != 1) {
                                    drone.radio().send(ByteBuffer.allocate(1)); // the medium knows a drone that talks
                                } else if (drone.radio().sendTo(drone.droneCount(), ByteBuffer.allocate(8))) {
                                    whispered++;
                                }
                                for (Datagram d : drone.radio().receive()) {
                                    heardFromOne += d.senderId() == 1 ? 1 : 0;
                                }
                            });
                        }

                        public DroneStats stats(long untilNanos) {
                            return new DroneStats(Map.of(), Map.of("whispered", whispered, "heardFromOne",
                                    heardFromOne));
                        }
                    });
                }
            }
            """;

    @TempDir
    static Path build;
    static Path jar;
    static Path whisper;

    @TempDir
    Path temp;

    @BeforeAll
    static void buildThePlugin() throws Exception {
        jar = PluginJars.build(build, "lab", "Facts", SOURCE);
        whisper = PluginJars.build(build.resolve("whisper"), "lab", "Whisper", WHISPER);
    }

    /** A datagram to one drone reaches it alone, on the in-memory medium and over a shared channel alike. */
    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void aDatagramToOneDroneReachesThatDroneAlone() throws Exception {
        for (String link : new String[] {"unrestricted", "csma"}) {
            Path out = temp.resolve("whisper-" + link);
            Cli.Result r = Cli.execute("run", "missions/multi/3-head-on-and-crossing", "--protocol", "whisper",
                    "--protocol-jar", whisper.toString(), "--link", link, "--collisions", "record", "--out",
                    out.toString());
            assertThat(r.exit()).as(r.err()).isIn(0, 3);
            JsonNode drones = new ObjectMapper().readTree(out.resolve("summary.json").toFile()).get("drones");
            long whispered = drones.get(0).get("counters").get("whispered").asLong();
            assertThat(whispered).as(link).isGreaterThan(10);
            assertThat(drones.get(1).get("counters").get("heardFromOne").asLong()).as(link).isZero();
            assertThat(drones.get(2).get("counters").get("heardFromOne").asLong()).as(link)
                    .isBetween(1L, whispered);
        }
    }

    private Path fly(String name, String seed, String config) throws Exception {
        Path out = temp.resolve(name);
        Path file = temp.resolve(name + ".properties");
        Files.writeString(file, config);
        Cli.Result r = Cli.execute("run", Cli.THESIS.resolve("2-head-on").toString(), "--protocol", "facts",
                "--protocol-jar", jar.toString(), "--protocol-config", file.toString(), "--seed", seed,
                "--collisions", "record", "--out", out.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        return out;
    }

    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void theContextTellsTheRunAndItsRandomNumbersRepeatWithTheSeed() throws Exception {
        Path first = fly("first", "7", "facts.mood = brisk\n");
        Path again = fly("again", "7", "facts.mood = brisk\n");
        Path other = fly("other", "8", "facts.mood = brisk\n");
        String one = Files.readString(first.resolve("protocol-files/drone-1/facts.txt"));
        String two = Files.readString(first.resolve("protocol-files/drone-2/facts.txt"));
        assertThat(one).startsWith("drones=2\nspeedMps=10.0\nmood=brisk\nlanded=true\ndraws=");
        assertThat(two).as("another drone, another stream").isNotEqualTo(one).startsWith("drones=2\n");
        assertThat(Files.readString(again.resolve("protocol-files/drone-1/facts.txt"))).isEqualTo(one);
        assertThat(Files.readString(other.resolve("protocol-files/drone-1/facts.txt"))).isNotEqualTo(one);
        // a measure, not a count: in summary.json and summary.txt, as the protocol gave it
        double landedAtS = new ObjectMapper().readTree(first.resolve("summary.json").toFile()).get("drones").get(0)
                .get("measures").get("landedAtS").asDouble();
        assertThat(landedAtS).isGreaterThan(100);
        assertThat(Files.readString(first.resolve("summary.txt")))
                .contains(String.format(java.util.Locale.ROOT, "    measures landedAtS=%.3f%n", landedAtS));
    }

    @Test
    void booleanAndChoiceValuesAreCheckedLikeTheOthers() throws Exception {
        for (String[] bad : new String[][] {{"facts.draw = yes\n", ":1: facts.draw: must be true or false, got yes"},
            {"facts.mood = angry\n", ":1: facts.mood: must be one of calm, brisk, got angry"}}) {
            Path file = temp.resolve("bad.properties");
            Files.writeString(file, bad[0]);
            Cli.Result r = Cli.execute("run", Cli.THESIS.resolve("2-head-on").toString(), "--protocol", "facts",
                    "--protocol-jar", jar.toString(), "--protocol-config", file.toString());
            assertThat(r.exit()).isEqualTo(2);
            assertThat(r.errLines()).containsExactly("collisionsim: " + file + bad[1]);
        }
    }
}
