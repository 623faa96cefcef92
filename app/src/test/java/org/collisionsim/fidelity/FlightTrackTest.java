package org.collisionsim.fidelity;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.report.TrackSample;
import org.junit.jupiter.api.Test;

/** The vehicle's own clock read from tracks whose time_boot_ms comes in steps, and the flat frame. */
class FlightTrackTest {

    private static final GeoPoint ORIGIN = new GeoPoint(39.48, -0.35, 0);

    private static TrackSample sample(double timeS, double vehicleTimeS) {
        return new TrackSample(timeS, 39.48, -0.35, 5, 0, 0, 0, 0, "AUTO", true, vehicleTimeS);
    }

    @Test
    void vehicleTimeInStepsIsReadFromTheFittedLine() {
        // as SITL at speed-up 5: reports every 0.1 simulated s, time_boot_ms in steps of 0.2 s, its clock at 0.95
        List<TrackSample> s = new ArrayList<>();
        for (int i = 0; i < 300; i++) {
            double truth = 100 + 0.95 * i * 0.1;
            s.add(sample(i * 0.1, Math.floor(truth / 0.2) * 0.2));
        }
        List<FlightTrack.Point> p = FlightTrack.of(s, ORIGIN).points();
        for (int i = 100; i < 200; i++) {
            assertThat(p.get(i).ownS()).isCloseTo(100 + 0.95 * i * 0.1, within(0.12));
            assertThat(p.get(i).ownS()).isGreaterThan(p.get(i - 1).ownS());
        }
    }

    @Test
    void withoutVehicleTimesTheSimulationClockStandsIn() {
        List<FlightTrack.Point> p = FlightTrack.of(List.of(sample(1.5, Double.NaN), sample(1.6, Double.NaN)), ORIGIN)
                .points();
        assertThat(p).extracting(FlightTrack.Point::ownS).containsExactly(1.5, 1.6);
    }

    @Test
    void positionsAreMetresEastAndNorthOfTheOrigin() {
        double[] en = FlightTrack.eastNorth(ORIGIN, 39.49, -0.34);
        assertThat(en[0]).isCloseTo(857.9, within(1.0)); // 0.01° of longitude at 39.48°N
        assertThat(en[1]).isCloseTo(1111.9, within(1.0));
    }
}
