package org.collisionsim.fidelity;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import org.collisionsim.mission.Scenario;
import org.collisionsim.mission.ScenarioLoader;
import org.collisionsim.report.ResultsReader;
import org.junit.jupiter.api.Test;

/**
 * The phase splitter on a real flight: drone 1 of the SITL run that {@link EmulatorPinnedToSitlTest#RECORDED} was
 * recorded from (its results folder, cut to drone 1 and to the reports from 6 s before GUIDED to 6 s after the
 * disarm).
 */
class RecordedSitlFlightTest {

    private static final Path FOLDER = Path.of("app", "src", "test", "resources", "org", "collisionsim", "fidelity",
            "sitl-1-perpendicular-drone-1");

    @Test
    void theRecordedFlightSplitsIntoThePhasesRecordedFromIt() throws Exception {
        Scenario scenario = new ScenarioLoader().load(Path.of("missions", "thesis", "1-perpendicular"), 5, null);
        FlightPhases f = DroneFlights.of(scenario, new ResultsReader().read(FOLDER).result()).phases().get(1);

        FlightPhases recorded = ReferencePhases.read(EmulatorPinnedToSitlTest.RECORDED).get(1);
        assertThat(f.takeOffS()).isCloseTo(recorded.takeOffS(), within(0.006));
        assertThat(f.accelerationS()).isCloseTo(recorded.accelerationS(), within(0.006));
        assertThat(f.cruiseS()).hasSameSizeAs(recorded.cruiseS());
        assertThat(f.cruiseS().get(0)).isCloseTo(recorded.cruiseS().get(0), within(0.006));
        assertThat(f.turns()).isEmpty();
        assertThat(f.decelerationS()).isCloseTo(recorded.decelerationS(), within(0.006));
        assertThat(f.descentS()).isCloseTo(recorded.descentS(), within(0.006));
        assertThat(f.touchdownToDisarmS()).isCloseTo(recorded.touchdownToDisarmS(), within(0.006));
        assertThat(f.totalS()).isCloseTo(recorded.totalS(), within(0.006));
        double sum = f.accelerationS() + f.cruiseS().get(0) + f.decelerationS() + f.descentS()
                + f.touchdownToDisarmS();
        assertThat(sum).isCloseTo(f.totalS(), within(1e-9));
        // what SITL 3.5.7 does here: 9.5 m/s some 21 s after the start, the hard stop of a landing from a fast
        // waypoint, LAND_SPEED all the way down from 5 m, the disarm about 2 s after touchdown
        assertThat(f.accelerationS()).isBetween(19.0, 24.0);
        assertThat(f.decelerationS()).isBetween(1.0, 2.5);
        assertThat(f.descentS()).isBetween(7.5, 10.0);
        assertThat(f.touchdownToDisarmS()).isBetween(1.0, 3.5);
    }
}
