package org.collisionsim.fidelity;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The phase rules on made-up tracks whose phases are known (the recorded SITL flight: RecordedSitlFlightTest). */
class PhaseSplitterTest {

    private static final double DT = 0.1;

    /** A straight flight north: hover in AUTO, 1 m/s² to 10 m/s, cruise, brake at 5 m/s², descend, disarm. */
    private static List<FlightTrack.Point> straight(double cruiseS) {
        List<FlightTrack.Point> p = new ArrayList<>();
        double t = 0;
        for (; t < 2; t += DT) { // climbing in GUIDED: lift-off at 0.2 m, 95 % of 5 m at 4.75 m
            p.add(point(t, 0, 0, t * 2.5, 0, "GUIDED", true));
        }
        double north = 0;
        double speed = 0;
        double auto = t;
        for (; t < auto + 10 + cruiseS; t += DT) {
            speed = Math.min(10, t - auto);
            north += speed * DT;
            p.add(point(t, north, 0, 5, speed, "AUTO", true));
        }
        double stop = t;
        for (; speed > 0; t += DT) {
            speed = Math.max(0, 10 - 5 * (t - stop));
            north += speed * DT;
            p.add(point(t, north, 0, 5, speed, "AUTO", true));
        }
        double descent = t;
        for (double alt = 5; alt > 0; t += DT) {
            alt = Math.max(0, 5 - 0.5 * (t - descent));
            p.add(point(t, north, 0, alt, 0, "AUTO", true));
        }
        double touchdown = t;
        for (; t < touchdown + 2; t += DT) {
            p.add(point(t, north, 0, 0, 0, "AUTO", true));
        }
        p.add(point(t, north, 0, 0, 0, "AUTO", false));
        return p;
    }

    private static FlightTrack.Point point(double t, double north, double east, double alt, double speed, String mode,
                                           boolean armed) {
        return new FlightTrack.Point(t, east, north, alt, speed, mode, armed);
    }

    @Test
    void aStraightFlightSplitsIntoPhasesThatAddUpToTheTotal() {
        List<FlightTrack.Point> p = straight(100);
        double endNorth = p.get(p.size() - 1).northM();
        FlightPhases f = PhaseSplitter.split(new FlightTrack(p), List.of(new double[] {0, 0},
                new double[] {0, endNorth + 40}), 10, Double.NaN);

        assertThat(f.takeOffS()).isCloseTo(1.8, within(0.11)); // 0.2 m → 4.75 m at 2.5 m/s
        assertThat(f.accelerationS()).isCloseTo(9.5, within(0.11));
        assertThat(f.cruiseS()).singleElement().satisfies(c -> assertThat(c).isCloseTo(100.5, within(0.11)));
        assertThat(f.turns()).isEmpty();
        assertThat(f.decelerationS()).isCloseTo(2.0, within(0.11)); // 10 → 0.5 m/s at 5 m/s²
        assertThat(f.descentS()).isCloseTo(10.1, within(0.11)); // from under 0.5 m/s, the last of the stop, to 0.1 m
        assertThat(f.touchdownToDisarmS()).isCloseTo(2.2, within(0.21));
        double sum = f.accelerationS() + f.cruiseS().get(0) + f.decelerationS() + f.descentS()
                + f.touchdownToDisarmS();
        assertThat(sum).isCloseTo(f.totalS(), within(1e-9));
    }

    @Test
    void theRunsFlightTimeSetsWhereTheTestStarted() {
        List<FlightTrack.Point> p = straight(50);
        double autoToDisarm = PhaseSplitter.split(new FlightTrack(p), List.of(new double[] {0, 0},
                new double[] {0, 1000}), 10, Double.NaN).totalS();
        FlightPhases f = PhaseSplitter.split(new FlightTrack(p), List.of(new double[] {0, 0},
                new double[] {0, 1000}), 10, autoToDisarm + 1.5);
        // the test started 1.5 s before the first report in AUTO: the commands, then the HEARTBEAT that shows AUTO
        assertThat(f.totalS()).isCloseTo(autoToDisarm + 1.5, within(1e-9));
        assertThat(f.accelerationS()).isCloseTo(9.5 + 1.5, within(0.11));
    }

    @Test
    void aTurnIsTheTimeBelowCruiseAroundTheWaypointAndItsCutTheClosestApproach() {
        List<FlightTrack.Point> p = new ArrayList<>();
        double t = 0;
        // AUTO at 10 m/s north to (0, 500), then east; the turn slows to 6 m/s, passing 12 m inside the corner
        for (double n = 0; n < 480; n += 1, t += DT) {
            p.add(point(t, n, 0, 5, 10, "AUTO", true));
        }
        for (int i = 0; i <= 40; i++, t += DT) {
            double a = Math.PI / 2 * i / 40;
            p.add(point(t, 480 + 20 * Math.sin(a) - 8.5 * Math.sin(2 * a) / 2, 20 * (1 - Math.cos(a)), 5,
                    6 + 4 * Math.abs(i - 20) / 20.0 - (i == 0 || i == 40 ? 0.01 : 0), "AUTO", true));
        }
        for (double e = 21; e < 800; e += 1, t += DT) {
            p.add(point(t, 500, e, 5, 10, "AUTO", true));
        }
        for (double alt = 5; alt >= 0; alt -= 0.05, t += DT) {
            p.add(point(t, 500, 800, alt, 0, "AUTO", true));
        }
        p.add(point(t, 500, 800, 0, 0, "AUTO", false));

        FlightPhases f = PhaseSplitter.split(new FlightTrack(p), List.of(new double[] {0, 0},
                new double[] {0, 500}, new double[] {1000, 500}), 10, Double.NaN);

        assertThat(f.cruiseS()).hasSize(2);
        assertThat(f.turns()).singleElement().satisfies(turn -> {
            // below 9.5 m/s from the third to the 37th point of the curve: from the second to the 38th
            assertThat(turn.durationS()).isCloseTo(36 * DT, within(1e-6));
            assertThat(turn.cornerCutM()).isBetween(8.0, 16.0);
        });
    }

    @Test
    void aTrackWithoutAPhaseSaysWhichIsMissing() {
        List<FlightTrack.Point> hover = List.of(point(0, 0, 0, 5, 0, "GUIDED", true),
                point(1, 0, 0, 5, 0, "GUIDED", true));
        assertThatThrownBy(() -> PhaseSplitter.split(new FlightTrack(hover), List.of(new double[] {0, 0},
                new double[] {0, 100}), 10, Double.NaN)).hasMessage("never in AUTO");
        List<FlightTrack.Point> slow = List.of(point(0, 0, 0, 5, 0, "AUTO", true), point(1, 0, 1, 5, 1, "AUTO", true),
                point(2, 0, 2, 5, 0, "AUTO", false));
        assertThatThrownBy(() -> PhaseSplitter.split(new FlightTrack(slow), List.of(new double[] {0, 0},
                new double[] {0, 100}), 10, Double.NaN)).hasMessage("never at 95 % of 10.0 m/s");
    }
}
