package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * A researcher's plug-in in its own jar, built here from source: listed by {@code protocols}, configured from its
 * own file, flown with {@code --protocol-jar}; its figures in summary.json; one that throws on a drone is reported
 * for that drone and the run goes on; one that blocks voids the run, naming it.
 */
class ProtocolPluginTest {

    /**
     * Every drone says hello on the radio every period and counts what it hears; on drone {@code fault.drone}
     * it throws, sleeps (interruptibly) or blocks for good ({@code fault = throw|sleep|block}) at the first hello
     * after the test started. It also tells
     * whether it can load an engine class.
     */
    private static final String SOURCE = """
            package lab;

            import java.nio.ByteBuffer;
            import java.nio.file.Path;
            import java.time.Duration;
            import java.util.LinkedHashMap;
            import java.util.List;
            import java.util.Map;
            import org.collisionsim.api.*;

            public final class Hello implements ProtocolFactory {
                static final List<Parameter> PARAMETERS = List.of(
                        Parameter.number("hello.periodMs", Parameter.Type.MILLIS, "ms", "500", 50, 60000,
                                "Time between two hellos"),
                        new Parameter("fault", "fault", Parameter.Type.TEXT, "", "none", 0, 0,
                                "none, throw, sleep or block"),
                        Parameter.number("fault.drone", Parameter.Type.INTEGER, "", "1", 1, 255,
                                "The drone it goes wrong on"));

                public String name() { return "hello"; }
                public String description() { return "Says hello on the radio, counts the hellos it hears"; }
                public List<Parameter> parameters() { return PARAMETERS; }

                public Protocol configure(Path file) throws InputException {
                    ParameterValues v = Parameters.load(file, PARAMETERS);
                    return new Protocol() {
                        public String name() { return "hello"; }
                        public Map<String, String> parameters() { return v.asMap(); }
                        public DroneProtocol create(DroneContext drone) { return new OnDrone(drone, v); }
                    };
                }

                static final class OnDrone implements DroneProtocol {
                    final DroneContext drone;
                    final ParameterValues v;
                    long sent, heard, afterTest, testStart;
                    boolean testOn;

                    OnDrone(DroneContext drone, ParameterValues v) { this.drone = drone; this.v = v; }

                    public void start() {
                        drone.every(v.millis("hello.periodMs"), () -> {
                            if (testOn && drone.droneId() == v.integer("fault.drone")) {
                                if (v.text("fault").equals("throw")) {
                                    throw new IllegalStateException("boom");
                                }
                                if (v.text("fault").equals("block")) {
                                    while (true) {
                                        try { Thread.sleep(60_000); } catch (InterruptedException e) { }
                                    }
                                }
                                if (v.text("fault").equals("sleep")) {
                                    try { Thread.sleep(60_000); } catch (InterruptedException e) { return; }
                                }
                            }
                            if (drone.radio().send(ByteBuffer.wrap(new byte[] {(byte) drone.droneId()}))) {
                                sent++;
                            }
                            heard += drone.radio().receive().size();
                            if (testOn) {
                                afterTest++;
                            }
                        });
                    }

                    public void testStarted() { testOn = true; testStart = drone.nowNanos(); }

                    public DroneStats stats(long untilNanos) {
                        Map<String, Long> c = new LinkedHashMap<>();
                        c.put("hellosSent", sent);
                        c.put("hellosHeard", heard);
                        c.put("ticksInTest", afterTest);
                        c.put("engineVisible", engineVisible() ? 1L : 0L);
                        return new DroneStats(Map.of("NORMAL", (untilNanos - testStart) / 1e9), c);
                    }

                    static boolean engineVisible() {
                        try {
                            Class.forName("org.collisionsim.experiment.Runner");
                            return true;
                        } catch (ClassNotFoundException e) {
                            return false;
                        }
                    }
                }
            }
            """;

    @TempDir
    static Path build;
    static Path jar;

    @TempDir
    Path temp;

    @BeforeAll
    static void buildThePlugin() throws Exception {
        jar = PluginJars.build(build, "lab", "Hello", SOURCE);
    }

    private Path config(String extra) throws Exception {
        Path file = temp.resolve("hello.properties");
        Files.writeString(file, "hello.periodMs = 200\n" + extra);
        return file;
    }

    private JsonNode fly(String extra) throws Exception {
        Path out = temp.resolve("out");
        Cli.Result r = Cli.execute("run", Cli.THESIS.resolve("1-perpendicular").toString(), "--protocol", "hello", "--protocol-jar", jar.toString(), "--protocol-config",
                config(extra).toString(), "--out", out.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        JsonNode summary = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        assertThat(summary.get("outcome").asText()).isEqualTo("completed");
        assertThat(summary.get("protocol").asText()).isEqualTo("hello");
        assertThat(summary.get("drones")).allSatisfy(d -> assertThat(d.get("landed").asBoolean()).isTrue());
        return summary;
    }

    @Test
    void protocolsListsThePluginWithItsParameters() {
        PrintStream stdout = System.out;
        ByteArrayOutputStream buffer = new ByteArrayOutputStream();
        String listing;
        synchronized (System.class) {
            System.setOut(new PrintStream(buffer, true, StandardCharsets.UTF_8));
            try {
                assertThat(Main.execute("protocols", "--protocol-jar", jar.toString())).isZero();
            } finally {
                System.setOut(stdout);
            }
            listing = buffer.toString(StandardCharsets.UTF_8);
        }
        assertThat(listing).contains("hello - Says hello on the radio, counts the hellos it hears (" + jar + ")",
                "hello.periodMs", "[50, 60000]", "Time between two hellos", "thesis - ", "none - ");
    }

    @Test
    void itsOwnPropertiesAreCheckedLikeTheThesisOnes() throws Exception {
        Path file = temp.resolve("bad.properties");
        Files.writeString(file, "# mine\nhello.periodMs = 10\n");
        Cli.Result r = Cli.execute("run", Cli.THESIS.resolve("1-perpendicular").toString(), "--protocol", "hello",
                "--protocol-jar", jar.toString(), "--protocol-config", file.toString());
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.errLines()).hasSize(1);
        assertThat(r.err()).contains(file + ":2: hello.periodMs: must be [50, 60000], got 10");
        Files.writeString(file, "hello.period = 10\n");
        assertThat(Cli.execute("run", Cli.THESIS.resolve("1-perpendicular").toString(), "--protocol", "hello",
                "--protocol-jar", jar.toString(), "--protocol-config", file.toString()).err())
                .contains(file + ":1: unknown key 'hello.period'");
        Cli.Result unknown = Cli.execute("run", Cli.THESIS.resolve("1-perpendicular").toString(), "--protocol",
                "nosuch", "--protocol-jar", jar.toString());
        assertThat(unknown.err()).contains("--protocol: unknown protocol 'nosuch'", "hello", "thesis");
    }

    /**
     * A plug-in compiled against the whole simulator that keeps an engine class (here only as a field's type, which
     * javac accepts and the JVM links late) is refused when its jar loads, in one line naming the class.
     */
    @Test
    void aPluginThatUsesAClassOutsideTheApiIsRefusedWhenItLoads() throws Exception {
        String spy = SOURCE.replace("public final class Hello implements ProtocolFactory {",
                "public final class Spy implements ProtocolFactory {\n    static org.collisionsim.experiment.RunSpec seen;")
                .replace("return \"hello\"; }\n                public String description()",
                        "return \"spy\"; }\n                public String description()");
        Path spyJar = PluginJars.build(temp.resolve("spy"), "lab", "Spy", spy.replace("Hello", "Spy"));
        for (String command : new String[] {"protocols", "run"}) {
            Cli.Result r = command.equals("protocols") ? Cli.execute("protocols", "--protocol-jar", spyJar.toString())
                    : Cli.execute("run", Cli.THESIS.resolve("1-perpendicular").toString(), "--protocol", "spy",
                            "--protocol-jar", spyJar.toString());
            assertThat(r.exit()).as(r.err()).isEqualTo(2);
            assertThat(r.errLines()).containsExactly("collisionsim: " + spyJar + ": lab/Spy.class uses "
                    + "org.collisionsim.experiment.RunSpec, which is not part of the protocol API (a plug-in may use "
                    + "org.collisionsim.api and the Java platform only)");
        }
    }

    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void aPluginJarIsFlownAndItsFiguresAreInTheResults() throws Exception {
        JsonNode summary = fly("collision.distanceM = 4\n");
        for (JsonNode d : summary.get("drones")) {
            JsonNode c = d.get("counters");
            assertThat(c.get("hellosSent").asLong()).as("drone %s", d.get("id")).isGreaterThan(100);
            assertThat(c.get("hellosHeard").asLong()).as("drone %s", d.get("id")).isGreaterThan(50);
            assertThat(c.get("engineVisible").asLong()).as("the engine is out of its reach").isZero();
            assertThat(d.get("stateTimesS").get("NORMAL").asDouble()).isGreaterThan(100);
            assertThat(d.has("protocolFailure")).isFalse();
        }
        assertThat(summary.get("configuration").get("protocol.hello.periodMs").asText()).isEqualTo("200");
        // the engine's keys its file may set, with the values the run used, set or not
        assertThat(summary.get("configuration").get("collision.distanceM").asText()).isEqualTo("4.0");
        assertThat(summary.get("configuration").get("collision.altitudeM").asText()).isEqualTo("20.0");
        assertThat(summary.get("configuration").get("collision.checkPeriodMs").asText()).isEqualTo("500");
        assertThat(summary.get("beacons").get("sent").asLong()).isGreaterThan(200);
    }

    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void aPluginThatThrowsIsReportedForItsDroneAndTheRunGoesOn() throws Exception {
        assertFaultOnDroneOne(fly("fault = throw\n"), "threw java.lang.IllegalStateException: boom in timer");
    }

    /** Caught by the watchdog and interrupted, it returns: the run fails loudly, naming it, its results written. */
    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void aPluginThatSleepsInACallbackVoidsTheRunNamingIt() throws Exception {
        Path out = temp.resolve("out");
        Cli.Result r = Cli.execute("run", Cli.THESIS.resolve("1-perpendicular").toString(), "--protocol", "hello",
                "--protocol-jar", jar.toString(), "--protocol-config", config("fault = sleep\n").toString(),
                "--out", out.toString());
        assertThat(r.exit()).as(r.err()).isEqualTo(4);
        JsonNode summary = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        assertThat(summary.get("outcome").asText()).isEqualTo("aborted");
        assertThat(summary.get("abortReason").asText()).startsWith("protocol hello on drone 1, in timer waited")
                .endsWith("the run is void");
        assertThat(summary.get("drones")).allSatisfy(d -> assertThat(d.get("landed").asBoolean()).isTrue());
    }

    /** One that ignores the interrupt never returns: the run is abandoned in one line, nothing half-written. */
    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void aPluginThatBlocksForGoodIsAbandonedNamingIt() throws Exception {
        Path out = temp.resolve("out");
        Cli.Result r = Cli.execute("run", Cli.THESIS.resolve("1-perpendicular").toString(), "--protocol", "hello",
                "--protocol-jar", jar.toString(), "--protocol-config", config("fault = block\n").toString(),
                "--out", out.toString());
        assertThat(r.exit()).as(r.err()).isEqualTo(4);
        assertThat(r.errLines()).singleElement().asString().startsWith(
                "collisionsim: protocol hello on drone 1, in timer waited").contains("the run was abandoned");
        assertThat(out.resolve("summary.json")).doesNotExist();
    }

    private static void assertFaultOnDroneOne(JsonNode summary, String why) {
        JsonNode one = summary.get("drones").get(0);
        JsonNode two = summary.get("drones").get(1);
        assertThat(one.get("protocolFailure").asText()).contains("protocol hello " + why,
                "it no longer runs on this drone");
        assertThat(one.get("counters").size()).as("a failed drone reports nothing").isZero();
        assertThat(two.has("protocolFailure")).isFalse();
        // Drone 2's protocol kept its period all the test long (some 25 s of flight at 5 Hz).
        assertThat(two.get("counters").get("ticksInTest").asLong()).isGreaterThan(100);
    }
}
