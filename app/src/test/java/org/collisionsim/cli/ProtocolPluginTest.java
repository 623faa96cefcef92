package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.collisionsim.experiment.Outcome;
import org.collisionsim.experiment.ProtocolCatalog;
import org.collisionsim.mission.ScenarioLoader;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * A researcher's plug-in in its own jar, built here from source: listed by {@code protocols}, configured from its
 * own file, flown with {@code --protocol-jar}; its figures in summary.json; one that throws on a drone costs that
 * drone its protocol only (the drone goes back on its mission, the run completes with the failure recorded, the
 * figures kept), one that blocks voids the run, naming it; a view that throws stops nothing; a default that no
 * file could hold refuses the plug-in when it loads.
 */
class ProtocolPluginTest {

    /**
     * Every drone says hello on the radio every period and counts what it hears; on drone {@code fault.drone}
     * it throws, sleeps (interruptibly) or blocks for good ({@code fault = throw|sleep|block}) at the first hello
     * after the test started; or it moves the drone aside ({@code aside}, {@code aside-stats}: its stats throw too)
     * or stops it ({@code stop}) 100 s into the test and throws 2 s later, the drone out of its mission; or its view
     * throws ({@code view}). It also tells whether it can load an engine class.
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
                                "none, throw, sleep, block, aside, aside-stats, stop or view"),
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
                    boolean testOn, left;

                    OnDrone(DroneContext drone, ParameterValues v) { this.drone = drone; this.v = v; }

                    boolean faulty() { return drone.droneId() == v.integer("fault.drone"); }

                    /** 100 s into the test (past the crossing) out of its mission, 2 s later a throw. */
                    void leaveTheMission() {
                        long ms = (drone.nowNanos() - testStart) / 1_000_000;
                        if (ms >= 100_000 && !left) {
                            left = true;
                            if (v.text("fault").equals("stop")) {
                                drone.stop();
                            } else {
                                UtmPoint p = drone.state().utm();
                                var aside = drone.moveTo(drone.toGeo(new UtmPoint(p.eastingM() + 30, p.northingM(),
                                        p.altM(), p.zone(), p.south())));
                                if (v.text("fault").equals("aside-outcome")) {
                                    aside.thenAccept(o -> { throw new IllegalStateException("boom in its outcome"); });
                                }
                            }
                        }
                        if (ms >= 102_000 && !v.text("fault").equals("aside-outcome")) {
                            throw new IllegalStateException("boom out of its mission");
                        }
                    }

                    public void start() {
                        drone.every(v.millis("hello.periodMs"), () -> {
                            if (testOn && faulty() && v.text("fault").matches("aside.*|stop")) {
                                leaveTheMission();
                            }
                            if (testOn && faulty()) {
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

                    public ProtocolView view(long nowNanos) {
                        if (faulty() && v.text("fault").equals("view")) {
                            throw new IllegalStateException("no view");
                        }
                        return new ProtocolView(left ? "ASIDE" : "NORMAL", -1, List.of());
                    }

                    public DroneStats stats(long untilNanos) {
                        if (faulty() && v.text("fault").equals("aside-stats")) {
                            throw new IllegalStateException("no stats either");
                        }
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
        return fly(extra, Outcome.COMPLETED);
    }

    /** A run of 1-perpendicular with the plug-in, ended as {@code expected} with every drone landed. */
    private JsonNode fly(String extra, Outcome expected) throws Exception {
        Path out = temp.resolve("out");
        Cli.Result r = Cli.execute("run", Cli.THESIS.resolve("1-perpendicular").toString(), "--protocol", "hello", "--protocol-jar", jar.toString(), "--protocol-config",
                config(extra).toString(), "--out", out.toString());
        assertThat(r.exit()).as(r.err()).isEqualTo(expected.exitCode());
        JsonNode summary = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        assertThat(summary.get("outcome").asText()).isEqualTo(expected.label());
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
        JsonNode summary = fly("fault = throw\n", Outcome.COMPLETED_WITH_FAILURE);
        assertFaultOnDroneOne(summary, "threw java.lang.IllegalStateException: boom in timer");
        // it gave no order: the drone flew its mission all along, and the engine gave none either
        assertThat(summary.get("drones").get(0).get("protocolFailure").asText()).doesNotContain("the engine");
    }

    /**
     * Thrown while its drone hovers aside in GUIDED: the drone goes back on its mission, flies it to its end and lands
     * there; the other drone's protocol runs on; the run completes, with the failure; what it counted is kept.
     */
    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void aPluginThatThrowsWithItsDroneAsideCostsThatDroneItsProtocolOnly() throws Exception {
        JsonNode summary = fly("fault = aside\n", Outcome.COMPLETED_WITH_FAILURE);
        assertFaultOnDroneOne(summary, "threw java.lang.IllegalStateException: boom out of its mission in timer");
        assertThat(summary.get("protocolFailures").asInt()).isEqualTo(1);
        JsonNode one = summary.get("drones").get(0);
        assertThat(one.get("protocolFailure").asText()).endsWith("; the engine put it back on its mission");
        assertThat(one.get("waypointsReached").asInt()).as("to the end of its mission")
                .isEqualTo(missionItems("1-perpendicular", 1));
        // the ticks of its 102 s of test at 5 Hz, and its state times: gathered before it failed, kept
        assertThat(one.get("counters").get("ticksInTest").asLong()).isBetween(505L, 515L);
        assertThat(one.get("counters").get("hellosSent").asLong()).isGreaterThan(505);
        assertThat(one.get("stateTimesS").get("NORMAL").asDouble()).isGreaterThan(100);
        assertThat(modes(temp.resolve("out").resolve("drone-1.csv")))
                .as("its mission, aside in GUIDED, its mission again to the end (its LAND item)")
                .endsWith("AUTO", "GUIDED", "AUTO");
        assertThat(Files.readString(temp.resolve("out").resolve("summary.txt"))).contains(
                "outcome:             completed-with-failure",
                "protocol failed on:  drone 1 (the drone flew on without it)");
    }

    /**
     * A throw in what it chained on an order's outcome (a future would keep it to itself) fails it as a throw in any
     * callback does: the drone goes back to its mission and the run completes with the failure.
     */
    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void aThrowInWhatItChainedOnAnOrderIsAFailureToo() throws Exception {
        JsonNode summary = fly("fault = aside-outcome\n", Outcome.COMPLETED_WITH_FAILURE);
        assertFaultOnDroneOne(summary, "threw java.lang.IllegalStateException: boom in its outcome in an order's "
                + "outcome");
        assertThat(summary.get("drones").get(0).get("protocolFailure").asText())
                .endsWith("; the engine put it back on its mission");
    }

    /** Its stats throw too after it failed: the drone's figures are empty, and its failure line says so. */
    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void aFailedPluginWhoseStatsThrowTooReportsNoFiguresAndSaysSo() throws Exception {
        JsonNode one = fly("fault = aside-stats\n", Outcome.COMPLETED_WITH_FAILURE).get("drones").get(0);
        assertThat(one.get("counters").size()).isZero();
        assertThat(one.get("stateTimesS").size()).isZero();
        assertThat(one.get("protocolFailure").asText()).contains("boom out of its mission",
                "the engine put it back on its mission", "then it threw java.lang.IllegalStateException: no stats "
                        + "either in stats, so it reports no figures");
    }

    /**
     * A battery with the plug-in stopping its drone (LOITER, under control) before it throws: the run completes and
     * battery.txt says which drone the protocol failed on, instead of "aborted".
     */
    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void aBatteryReportsTheProtocolFailureOfEachRun() throws Exception {
        Path scenarios = Files.createDirectories(temp.resolve("scenarios"));
        Cli.copyScenario("1-perpendicular", scenarios);
        Path out = temp.resolve("battery");
        int exit = Main.execute("battery", scenarios.toString(), "--protocol", "hello", "--protocol-jar",
                jar.toString(), "--protocol-config", config("fault = stop\n").toString(), "--jobs", "1", "--out",
                out.toString());
        assertThat(exit).as(Files.readString(out.resolve("battery.log"))).isEqualTo(5);
        String table = Files.readString(out.resolve("battery.txt"));
        assertThat(table.lines().filter(l -> l.startsWith("1-perpendicular"))).hasSize(2).allSatisfy(row ->
                assertThat(row).contains("completed, protocol failed on drone 1, no collision w/o"));
        assertThat(Files.readString(out.resolve("1-perpendicular/with-avoidance/summary.txt")))
                .contains("completed-with-failure", "the engine put it back on its mission");
    }

    /** A view that throws is shown empty, said once; the protocol runs on (its hellos, no failure). */
    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void aViewThatThrowsStopsNothing() throws Exception {
        PrintStream stdout = System.out;
        ByteArrayOutputStream buffer = new ByteArrayOutputStream();
        JsonNode summary;
        synchronized (System.class) {
            System.setOut(new PrintStream(buffer, true, StandardCharsets.UTF_8));
            try {
                summary = fly("fault = view\n");
            } finally {
                System.setOut(stdout);
            }
        }
        JsonNode one = summary.get("drones").get(0);
        assertThat(one.has("protocolFailure")).isFalse();
        assertThat(one.get("counters").get("ticksInTest").asLong()).isGreaterThan(100);
        assertThat(buffer.toString(StandardCharsets.UTF_8).lines().filter(l -> l.contains("drone 1: protocol hello "
                + "threw java.lang.IllegalStateException: no view in view; its view is shown empty"))).hasSize(1);
        // protocol-states.csv, which view() feeds without the desktop: drone 2's states only
        assertThat(Files.readAllLines(temp.resolve("out").resolve("protocol-states.csv")))
                .anyMatch(l -> l.endsWith(",2,NORMAL")).noneMatch(l -> l.matches("[^,]*,1,.*"));
    }

    /** A default that no file could hold: the plug-in is refused when its jar loads, naming jar, plug-in and key. */
    @Test
    void aDefaultThatDoesNotParseRefusesThePluginWhenItLoads() throws Exception {
        for (String[] bad : new String[][] {{"1.5", "not a whole number: '1.5'"}, {"0", "must be [1, 255], got 0"}}) {
            Path badJar = variant("Bad", "bad", SOURCE.replace("\"\", \"1\", 1, 255", "\"\", \"" + bad[0]
                    + "\", 1, 255"));
            Cli.Result r = Cli.execute("protocols", "--protocol-jar", badJar.toString());
            assertThat(r.exit()).as(r.err()).isEqualTo(2);
            assertThat(r.errLines()).containsExactly("collisionsim: " + badJar + ": protocol bad: the default of "
                    + "fault.drone: " + bad[1]);
        }
    }

    /** The user's own file: a value that does not parse names the file, the line and the key. */
    @Test
    void aValueOfTheUsersFileThatDoesNotParseNamesFileLineAndKey() throws Exception {
        Path file = config("fault.drone = 1.5\n");
        Cli.Result r = Cli.execute("run", Cli.THESIS.resolve("1-perpendicular").toString(), "--protocol", "hello",
                "--protocol-jar", jar.toString(), "--protocol-config", file.toString());
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.errLines()).containsExactly("collisionsim: " + file + ":2: fault.drone: not a whole number: "
                + "'1.5'");
    }

    /**
     * A broken jar in protocols/ beside the program (its own JVM, to have a home of its own): a thesis run flies,
     * saying it in one warning line and in the run's warnings; `protocols` lists the rest and says it too.
     */
    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void aBrokenJarInTheProtocolsFolderIsSkippedWithAWarning() throws Exception {
        Path home = temp.resolve("home");
        Path broken = Files.createDirectories(home.resolve("protocols")).resolve("broken.jar");
        Files.writeString(broken, "not a jar");
        Path out = temp.resolve("out");
        Path log = temp.resolve("run.log");
        List<String> command = SharedMachineCliTest.javaCommand("run", Cli.THESIS.resolve("1-perpendicular")
                .toString(), "--out", out.toString());
        command.add(1, "-Dcollisionsim.home=" + home);
        Process run = new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(log.toFile()).start();
        assertThat(run.waitFor(5, TimeUnit.MINUTES)).isTrue();
        assertThat(run.exitValue()).as(Files.readString(log)).isZero();
        String warning = broken + ": not a readable jar: ";
        assertThat(Files.readAllLines(log).stream().filter(l -> l.startsWith("collisionsim: warning: " + warning)))
                .singleElement().asString().endsWith("; skipped (a jar of the protocols folder)");
        JsonNode summary = new ObjectMapper().readTree(out.resolve("summary.json").toFile());
        assertThat(summary.get("warnings")).anySatisfy(w -> assertThat(w.asText()).contains(warning));

        command = SharedMachineCliTest.javaCommand("protocols");
        command.add(1, "-Dcollisionsim.home=" + home);
        Process list = new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(log.toFile()).start();
        assertThat(list.waitFor(2, TimeUnit.MINUTES)).isTrue();
        assertThat(list.exitValue()).isZero();
        assertThat(Files.readString(log)).contains("thesis - ", "collisionsim: warning: " + warning);
    }

    /** What --protocol-jar does for run, it does for the desktop; a broken one is refused before any window. */
    @Test
    void theDesktopTakesProtocolJarsToo() throws Exception {
        Path other = variant("Other", "other", SOURCE);
        GuiCommand gui = new GuiCommand();
        new picocli.CommandLine(gui).parseArgs("--protocol-jar", jar.toString(), "--protocol-jar", other.toString());
        assertThat(gui.protocolJars).containsExactly(jar, other);
        ProtocolCatalog plugins = gui.plugins();
        assertThat(plugins.origin(plugins.find("hello"))).isEqualTo(jar.toString());
        assertThat(plugins.origin(plugins.find("other"))).isEqualTo(other.toString());
        Path missing = temp.resolve("missing.jar");
        Cli.Result r = Cli.execute("gui", "--protocol-jar", missing.toString());
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.errLines()).containsExactly("collisionsim: --protocol-jar: no readable file " + missing);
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

    /** A copy of the plug-in under another class and protocol name. */
    private Path variant(String className, String name, String source) throws Exception {
        return PluginJars.build(temp.resolve(name), "lab", className, source.replace("Hello", className)
                .replace("return \"hello\";", "return \"" + name + "\";"));
    }

    private static int missionItems(String scenario, int drone) throws Exception {
        return new ScenarioLoader().load(Cli.THESIS.resolve(scenario), 5, null).mission(drone).items().size();
    }

    /** The flight modes of a drone-&lt;id&gt;.csv, each change once. */
    private static List<String> modes(Path csv) throws Exception {
        List<String> lines = Files.readAllLines(csv);
        List<String> modes = new ArrayList<>();
        for (String line : lines.subList(1, lines.size())) {
            String mode = line.split(",")[8];
            if (modes.isEmpty() || !modes.get(modes.size() - 1).equals(mode)) {
                modes.add(mode);
            }
        }
        return modes;
    }

    private static void assertFaultOnDroneOne(JsonNode summary, String why) {
        JsonNode one = summary.get("drones").get(0);
        JsonNode two = summary.get("drones").get(1);
        assertThat(one.get("protocolFailure").asText()).contains("protocol hello " + why,
                "it no longer runs on this drone");
        assertThat(one.get("counters").get("hellosSent").asLong()).as("what it counted before it failed").isPositive();
        assertThat(two.has("protocolFailure")).isFalse();
        // Drone 2's protocol kept its period all the test long (some 25 s of flight at 5 Hz).
        assertThat(two.get("counters").get("ticksInTest").asLong()).isGreaterThan(100);
    }
}
