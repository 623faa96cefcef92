package org.collisionsim.fidelity;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.Map;
import org.collisionsim.clock.ClockMode;
import org.collisionsim.experiment.ExperimentListener;
import org.collisionsim.mission.Scenario;
import org.collisionsim.mission.ScenarioLoader;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.Wind;
import org.collisionsim.vehicle.emulator.EmulatedBackend;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The emulator's flight of thesis scenario 1, phase by phase, against ArduCopter 3.5.7 SITL's, recorded once
 * ({@link #RECORDED} names the command that recorded it): every phase within 2 % or 1 s, the flight time within
 * 1 % (issue 19). A change to the emulator's flight that drifts from SITL fails here.
 */
class EmulatorPinnedToSitlTest {

    static final Path RECORDED = Path.of("app", "src", "test", "resources", "org", "collisionsim", "fidelity",
            "1-perpendicular-sitl.properties");

    @TempDir
    Path temp;

    @Test
    void scenarioOneFliesWithinTheBoundsOfSitlPhaseByPhase() throws Exception {
        Scenario scenario = new ScenarioLoader().load(Path.of("missions", "thesis", "1-perpendicular"), 5, null);
        RunResult run = new FidelityRun(EmulatedBackend.NAME, ClockMode.VIRTUAL, 1, null, Path.of("config"),
                Wind.CALM).fly(scenario, temp, ExperimentListener.SILENT);
        Map<Integer, FlightPhases> sitl = ReferencePhases.read(RECORDED);

        FidelityReport report = FidelityReport.of(scenario.name(), "SITL", sitl, Map.of(),
                DroneFlights.of(scenario, run));

        System.out.print(report.format());
        assertThat(report.drones()).hasSize(2);
        assertThat(report.within()).as(report.format()).isTrue();
    }
}
