package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.link.LinkModels;
import org.collisionsim.mission.Scenario;
import org.collisionsim.mission.ScenarioLoader;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.sitl.RealSitl;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Scenario 1 on two real SITL processes, each behind a real MAVProxy ({@code --via mavproxy}) that forwards its
 * MAVLink by UDP to the controller, as MAVProxy does from a VM; skipped without ARDUCOPTER_BIN or mavproxy.py.
 */
@Tag("sitl")
class SitlMavproxyFlightTest {

    /** As SitlFlightTest: a loaded 2-core machine keeps up. */
    private static final double SPEEDUP = 3;

    @TempDir
    Path out;

    @Test
    void fliesThePerpendicularScenarioThroughMavproxyAndEndsEveryMavproxy() throws Exception {
        Path binary = RealSitl.binaryOrSkip();
        Path mavproxy = RealSitl.mavproxyOrSkip();
        Scenario scenario = new ScenarioLoader().load(Path.of("missions/thesis/1-perpendicular"), 5, null);
        RunSpec spec = new RunSpec(scenario, "sitl", ExperimentConfig.defaults(2, SPEEDUP, 5, 1), binary,
                Path.of("config"), out, ProtocolCatalog.builtIn().find("none").configure(null), MediumConfig.defaults(), LinkModels.parse("unrestricted"),
                Experiment.CollisionPolicy.RECORD)
                .withVehicles(new VehicleOptions(new InetSocketAddress("127.0.0.1", 0), null, mavproxy.toString()));

        RunResult result = new Runner().run(spec, ExperimentListener.SILENT);

        assertThat(result.outcome()).as("abort reason: %s", result.abortReason()).isEqualTo("completed");
        for (DroneResult d : result.drones()) {
            assertThat(d.landed()).as("drone %d landed", d.id()).isTrue();
            assertThat(d.flightTimeS()).as("drone %d flight time", d.id()).isBetween(140.0, 220.0);
        }
        for (String file : List.of("mavproxy-1.tlog", "mavproxy-2.tlog", "mavproxy-1.log", "sitl-2.log")) {
            assertThat(out.resolve(file)).isNotEmptyFile();
        }
        assertThat(Files.readString(out.resolve("mavproxy-2.log"))).contains("online system 2");
        String marker = out.toAbsolutePath().toString();
        assertThat(ProcessHandle.allProcesses().filter(p -> p.info().commandLine()
                .map(c -> c.contains("mavproxy") && c.contains(marker)).orElse(false)).filter(ProcessHandle::isAlive))
                .as("MAVProxy processes left").isEmpty();
    }
}
