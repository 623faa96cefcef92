package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.ResourceLock;
import org.junit.jupiter.api.io.TempDir;

/** The command line: bad input is one line and exit 2 with nothing flown; good input flies and sets the exit code. */
class CliTest {

    @TempDir
    Path temp;

    private Path out() {
        return temp.resolve("out");
    }

    /** Runs {@code run SCENARIO args... --out OUT} and checks the bad-input contract; returns the one line. */
    private String badRun(Path scenario, String... args) {
        List<String> all = new ArrayList<>(List.of("run", scenario.toString(), "--out", out().toString()));
        all.addAll(List.of(args));
        return bad(all.toArray(String[]::new));
    }

    private String bad(String... args) {
        Cli.Result r = Cli.execute(args);
        assertThat(r.exit()).as(r.err()).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(r.errLines()).as(r.err()).hasSize(1);
        String line = r.errLines().get(0);
        assertThat(line).startsWith("collisionsim: ").doesNotContain("Exception", "\tat ");
        assertThat(out()).doesNotExist();
        return line;
    }

    @Test
    void aMissingScenarioFolderIsNamed() {
        Path missing = temp.resolve("no-such-scenario");
        assertThat(badRun(missing)).contains(missing.toString(), "not found");
    }

    @Test
    void malformedKmlIsNamedWithItsLine() throws Exception {
        Path s = Cli.copyScenario("1-perpendicular", temp);
        Files.writeString(s.resolve("mission.kml"), """
                <?xml version="1.0" encoding="UTF-8"?>
                <kml xmlns="http://www.opengis.net/kml/2.2">
                <Document>
                <Placemark><LineString><coordinates>-0.34,39.48 -0.33,39.47</coordinates></LineString>
                </Document>
                </kml>
                """);
        assertThat(badRun(s)).contains(s.resolve("mission.kml") + ":5: ");
    }

    @Test
    void aNonNumericSpeedIsNamedWithItsLine() throws Exception {
        Path s = Cli.copyScenario("1-perpendicular", temp);
        Files.writeString(s.resolve("speeds.txt"), "10.0\nfast\n");
        assertThat(badRun(s)).contains(s.resolve("speeds.txt") + ":2: ", "fast");
    }

    @Test
    void fewerSpeedsThanDronesIsNamed() throws Exception {
        Path s = Cli.copyScenario("1-perpendicular", temp);
        Files.writeString(s.resolve("speeds.txt"), "10.0\n");
        assertThat(badRun(s)).contains(s.resolve("speeds.txt").toString(), "only 1 speed");
    }

    @Test
    void moreDronesThanMissionsIsRefused() {
        assertThat(badRun(Cli.THESIS.resolve("1-perpendicular"), "--drones", "3")).contains("3 drones",
                "1-perpendicular");
    }

    @Test
    void aNegativeSpeedupIsRefused() {
        assertThat(badRun(Cli.THESIS.resolve("1-perpendicular"), "--speedup", "-1")).contains("--speedup");
    }

    @Test
    void theClockIsVirtualOrScaledAndVirtualTimeIsTheEmulatorsAlone() {
        Path s = Cli.THESIS.resolve("1-perpendicular");
        assertThat(badRun(s, "--clock", "fast")).contains("--clock", "fast");
        assertThat(badRun(s, "--clock", "virtual", "--speedup", "5")).contains("--speedup", "virtual");
        assertThat(badRun(s, "--clock", "virtual", "--backend", "sitl", "--sitl-bin", "/bin/true"))
                .contains("--clock virtual", "sitl");
    }

    @Test
    void anUnknownLinkIsRefused() {
        assertThat(badRun(Cli.THESIS.resolve("1-perpendicular"), "--link", "bogus")).contains("--link", "bogus");
    }

    @Test
    void protocolIsOnOrOff() {
        assertThat(badRun(Cli.THESIS.resolve("1-perpendicular"), "--protocol", "maybe")).contains("--protocol",
                "maybe");
    }

    @Test
    void aBadProtocolConfigValueNamesFileLineAndKey() throws Exception {
        Path config = temp.resolve("protocol.properties");
        Files.writeString(config, "# mine\nbeacon.periodMs = soon\n");
        assertThat(badRun(Cli.THESIS.resolve("1-perpendicular"), "--protocol-config", config.toString()))
                .contains(config + ":2: ", "beacon.periodMs");
    }

    @Test
    void theSitlBackendNeedsAnExistingBinary() {
        Path binary = temp.resolve("nowhere").resolve("arducopter");
        assertThat(badRun(Cli.THESIS.resolve("1-perpendicular"), "--backend", "sitl", "--sitl-bin",
                binary.toString())).contains(binary.toString(), "not found");
    }

    @Test
    void anUnknownBackendIsRefused() {
        assertThat(badRun(Cli.THESIS.resolve("1-perpendicular"), "--backend", "vagrantish")).contains("--backend");
    }

    @Test
    void vmAndMavproxyOptionsAreCheckedBeforeAnythingStarts() {
        Path scenario = Cli.THESIS.resolve("1-perpendicular");
        assertThat(badRun(scenario, "--backend", "vagrant")).contains("--vm-dir");
        assertThat(badRun(scenario, "--vm-dir", temp.toString())).contains("--vm-dir", "only with --backend vagrant");
        assertThat(badRun(scenario, "--backend", "vagrant", "--vm-dir", temp.resolve("none").toString()))
                .contains("--vm-dir", "not a folder");
        assertThat(badRun(scenario, "--via", "mavproxy")).contains("--via mavproxy", "--backend sitl");
        assertThat(badRun(scenario, "--via", "telepathy")).contains("--via");
        assertThat(badRun(scenario, "--host-ip", "drone.example")).contains("--host-ip");
        assertThat(badRun(scenario, "--port", "70000")).contains("--port");
    }

    @Test
    void emulateRefusesABadOut() {
        assertThat(bad("emulate", "--home", "39.48,-0.35,0,0", "--out", "tcp:127.0.0.1:14550")).contains("--out",
                "udp:HOST:PORT");
        assertThat(bad("emulate", "--home", "39.48,-0.35,0,0", "--out", "udp:127.0.0.1:0")).contains("--out");
    }

    @Test
    void emulateRefusesABadHome() {
        assertThat(bad("emulate", "--home", "bad")).contains("--home");
        assertThat(bad("emulate", "--home", "39.48,-0.35,0,zero")).contains("--home", "zero");
        assertThat(bad("emulate", "--home", "95,-0.35,0,0")).contains("latitude");
        assertThat(bad("emulate", "--drones", "0", "--home", "39.48,-0.35,0,0")).contains("--drones");
    }

    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void runFliesPerpendicularWithTheProtocolAndExitsZero() throws Exception {
        Cli.Result r = Cli.execute("run", Cli.THESIS.resolve("1-perpendicular").toString(), "--speedup", Cli.SPEEDUP,
                "--protocol-config", Cli.protocolConfig(temp).toString(), "--out", out().toString());

        assertThat(r.exit()).as(r.err()).isZero();
        JsonNode summary = new ObjectMapper().readTree(out().resolve("summary.json").toFile());
        assertThat(summary.get("outcome").asText()).isEqualTo("completed");
        assertThat(summary.get("protocol").asText()).isEqualTo("thesis");
        assertThat(summary.get("configuration").get("link").asText()).isEqualTo("80211a");
        assertThat(summary.get("drones")).allSatisfy(d -> assertThat(d.get("landed").asBoolean()).isTrue());
        assertThat(out().resolve("summary.txt")).exists();
    }

    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void runOfHeadOnWithoutTheProtocolStopsAtTheCollisionWithExitThree() throws Exception {
        Cli.Result r = Cli.execute("run", Cli.THESIS.resolve("2-head-on").toString(), "--protocol", "off",
                "--protocol-config", Cli.protocolConfig(temp).toString(), "--out",
                out().toString());

        assertThat(r.exit()).as(r.err()).isEqualTo(3);
        JsonNode summary = new ObjectMapper().readTree(out().resolve("summary.json").toFile());
        assertThat(summary.get("outcome").asText()).isEqualTo("collision");
        assertThat(summary.get("collisions")).hasSize(1);
        // stopped: both landed right after the collision, long before the end of their missions
        assertThat(summary.get("testDurationS").asDouble()).isLessThan(150.0);
    }
}
