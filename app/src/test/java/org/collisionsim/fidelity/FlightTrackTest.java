package org.collisionsim.fidelity;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.geo.Geodesy;
import org.collisionsim.report.TrackSample;
import org.junit.jupiter.api.Test;

/** The vehicle's own clock read from tracks whose time_boot_ms comes in steps, and the flat frame. */
class FlightTrackTest {

    private static final GeoPoint ORIGIN = new GeoPoint(39.48, -0.35, 0);

    private static TrackSample sample(double timeS, double northM, double vehicleTimeS) {
        return new TrackSample(timeS, 39.48 + Math.toDegrees(northM / Geodesy.EARTH_RADIUS_M), -0.35, 5, 0, 0, 0, 0,
                "AUTO", true, vehicleTimeS);
    }

    @Test
    void reportsSharingATimeBootCountShareItsStepWhateverTheRunsClockSaw() {
        // as SITL 3.5.7: a report every 0.1 s of its clock, 1 m apart, time_boot_ms moving on every other report;
        // the run receives reports 100–109 in one burst, and writes report 150 twice (a HEARTBEAT changed the mode)
        List<TrackSample> s = new ArrayList<>();
        for (int i = 0; i < 300; i++) {
            double received = i >= 100 && i < 110 ? 11.0 : 0.105 * i;
            s.add(sample(received, i, 100 + 0.2 * (i / 2)));
            if (i == 150) {
                TrackSample r = s.get(s.size() - 1);
                s.add(new TrackSample(r.timeS() + 0.01, r.latDeg(), r.lonDeg(), r.relativeAltM(), 0, 0, 0, 0, "LAND",
                        true, r.vehicleTimeS()));
            }
        }
        List<FlightTrack.Point> p = FlightTrack.of(s, ORIGIN).points();
        for (int i = 0; i < 298; i++) { // the last count has no next one to share: its two reports read it
            assertThat(p.get(i <= 150 ? i : i + 1).ownS()).isCloseTo(100 + 0.1 * i, within(1e-9));
        }
        assertThat(p.get(151).ownS()).isEqualTo(p.get(150).ownS());
        assertThat(p.get(151).mode()).isEqualTo("LAND");
    }

    @Test
    void withoutVehicleTimesTheSimulationClockStandsIn() {
        List<FlightTrack.Point> p = FlightTrack.of(List.of(sample(1.5, 0, Double.NaN), sample(1.6, 0, Double.NaN)),
                ORIGIN).points();
        assertThat(p).extracting(FlightTrack.Point::ownS).containsExactly(1.5, 1.6);
    }

    @Test
    void positionsAreMetresEastAndNorthOfTheOrigin() {
        double[] en = FlightTrack.eastNorth(ORIGIN, 39.49, -0.34);
        assertThat(en[0]).isCloseTo(857.9, within(1.0)); // 0.01° of longitude at 39.48°N
        assertThat(en[1]).isCloseTo(1111.9, within(1.0));
    }
}
