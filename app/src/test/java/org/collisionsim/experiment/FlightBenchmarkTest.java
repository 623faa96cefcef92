package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.time.Duration;
import org.collisionsim.geo.Geodesy;
import org.collisionsim.mission.Mission;
import org.collisionsim.mission.Scenario;
import org.junit.jupiter.api.Test;

/** The generated missions (the run itself is exercised through the bench command). */
class FlightBenchmarkTest {

    @Test
    void dronesStandOnALineAndFlyNorthAndBack() {
        Scenario s = FlightBenchmark.scenario(8, Duration.ofSeconds(60));
        assertThat(s.droneCount()).isEqualTo(8);
        for (int id = 1; id <= 8; id++) {
            Mission m = s.mission(id);
            assertThat(m.items()).hasSize(3);
            assertThat(m.takeOffAltitudeM()).isEqualTo(FlightBenchmark.ALTITUDE_M);
            assertThat(Geodesy.horizontalDistanceM(m.items().get(0).position(), m.items().get(2).position()))
                    .isLessThan(0.01);
            // UTM grid north, 1.7 degrees off true north here
            assertThat(m.startHeadingDeg()).isCloseTo(0, within(2.0));
            assertThat(s.speedMps(id)).isBetween(5.0, 10.0);
            // out and back, accelerating at 1 m/s² from rest each way, lasts beyond the 60 s window
            double legM = Geodesy.horizontalDistanceM(m.items().get(0).position(), m.items().get(1).position());
            double v = s.speedMps(id);
            assertThat(2 * (legM / v + v)).isGreaterThan(60).isLessThan(75);
        }
        assertThat(Geodesy.horizontalDistanceM(s.mission(1).start(), s.mission(2).start()))
                .isCloseTo(FlightBenchmark.SPACING_M, within(0.1));
        assertThat(s.speedMps(1)).isEqualTo(5.0);
        assertThat(s.speedMps(6)).isEqualTo(10.0);
        assertThat(s.speedMps(7)).isEqualTo(5.0);
    }

    @Test
    void aShortWindowStillGivesEveryDroneALeg() {
        Scenario s = FlightBenchmark.scenario(2, Duration.ofSeconds(1));
        assertThat(Geodesy.horizontalDistanceM(s.mission(2).items().get(0).position(),
                s.mission(2).items().get(1).position())).isGreaterThanOrEqualTo(19.9);
    }
}
