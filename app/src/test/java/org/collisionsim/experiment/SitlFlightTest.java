package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.link.LinkModels;
import org.collisionsim.mission.Scenario;
import org.collisionsim.mission.ScenarioLoader;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.sitl.RealSitl;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The whole lifecycle on two real ArduCopter SITL processes (the one named by ARDUCOPTER_BIN; skipped without
 * it): boot, GPS fix, set-up, take-off, the mission, LAND, shutdown. SITL instances and ports are chosen free by
 * the backend, so this runs beside other tests.
 */
@Tag("sitl")
class SitlFlightTest {

    /**
     * Low enough that a loaded 2-core machine keeps up: the flight times are read on the simulation clock, which
     * overstates them when SITL falls behind the speed-up.
     */
    private static final double SPEEDUP = 3;
    /** SPEC §9: 174 s each on SITL from the start to disarmed. */
    private static final double MIN_FLIGHT_S = 140;
    private static final double MAX_FLIGHT_S = 220;

    @TempDir
    Path out;
    private Path binary;

    @BeforeEach
    void needsSitl() {
        binary = RealSitl.binaryOrSkip();
    }

    @Test
    void fliesThePerpendicularScenarioWithoutAvoidanceAndLeavesNoProcess() throws Exception {
        Scenario scenario = new ScenarioLoader().load(Path.of("missions/thesis/1-perpendicular"), 5, null);
        RunSpec spec = new RunSpec(scenario, "sitl", ExperimentConfig.defaults(2, SPEEDUP, 5, 1), binary,
                Path.of("config"), out, ProtocolCatalog.builtIn().find("none").configure(null), MediumConfig.defaults(),
                LinkModels.parse("unrestricted"),
                Experiment.CollisionPolicy.RECORD);

        RunResult result = new Runner().run(spec, ExperimentListener.SILENT);

        assertThat(result.outcome()).as("abort reason: %s", result.abortReason()).isEqualTo("completed");
        assertThat(result.drones()).hasSize(2);
        for (DroneResult d : result.drones()) {
            assertThat(d.landed()).as("drone %d landed", d.id()).isTrue();
            assertThat(d.flightTimeS()).as("drone %d flight time", d.id()).isBetween(MIN_FLIGHT_S, MAX_FLIGHT_S);
        }
        assertThat(result.minSeparationM()).isGreaterThan(5); // the paths cross 25-30 m apart in time
        for (String file : List.of("summary.txt", "summary.json", "drone-1.csv", "drone-2.csv", "sitl-1.log")) {
            assertThat(out.resolve(file)).isNotEmptyFile();
        }
        assertThat(awaitNoSitlUnder(out)).as("arducopter processes left in %s", out).isEmpty();
    }

    /**
     * Our SITL processes are the ones whose defaults file lies in our out folder (other tests may run theirs);
     * each is given a few seconds to finish exiting.
     */
    private static List<ProcessHandle> awaitNoSitlUnder(Path folder) {
        String marker = folder.toAbsolutePath().toString();
        return ProcessHandle.allProcesses()
                .filter(p -> p.info().commandLine().map(c -> c.contains("arducopter") && c.contains(marker))
                        .orElse(false))
                .filter(p -> {
                    try {
                        p.onExit().get(10, TimeUnit.SECONDS);
                        return false;
                    } catch (Exception stillRunning) {
                        return true;
                    }
                })
                .toList();
    }
}
