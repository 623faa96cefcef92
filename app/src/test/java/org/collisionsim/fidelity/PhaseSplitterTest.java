package org.collisionsim.fidelity;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import java.util.function.DoubleUnaryOperator;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.geo.Geodesy;
import org.collisionsim.report.TrackSample;
import org.junit.jupiter.api.Test;

/**
 * The phase rules on made-up tracks whose phases are known (the recorded SITL flight: RecordedSitlFlightTest). The
 * tracks are positions only, each report moved by the speed flown over its step, as the splitter reads them.
 */
class PhaseSplitterTest {

    private static final double DT = 0.1;

    /** A made-up flight, one report every {@link #DT}. */
    private static final class Flight {
        final List<FlightTrack.Point> points = new ArrayList<>();
        int step;
        double east;
        double north;

        double t() {
            return step * DT;
        }

        /** One report, moved by {@code speed} at {@code heading} (radians from north) over the step to it. */
        Flight fly(double speed, double heading, double alt, String mode, boolean armed) {
            step++;
            east += speed * Math.sin(heading) * DT;
            north += speed * Math.cos(heading) * DT;
            points.add(new FlightTrack.Point(t(), east, north, alt, mode, armed));
            return this;
        }
    }

    /**
     * North in AUTO at {@code speed} (of the time since AUTO) for {@code autoS}, after a climb in GUIDED to 5 m; then
     * a brake at 5 m/s², the descent at 0.5 m/s and 2 s on the ground before the disarm.
     */
    private static Flight straight(DoubleUnaryOperator speed, double autoS) {
        Flight f = new Flight();
        while (f.t() < 2) { // lift-off at 0.2 m, 95 % of 5 m at 4.75 m
            f.fly(0, 0, f.t() * 2.5, "GUIDED", true);
        }
        double auto = f.t();
        while (f.t() < auto + autoS) {
            f.fly(speed.applyAsDouble(f.t() + DT / 2 - auto), 0, 5, "AUTO", true); // at mid-step: exact for ramps
        }
        double stop = f.t();
        double v = speed.applyAsDouble(autoS);
        while (f.t() < stop + v / 5) {
            f.fly(Math.max(0, v - 5 * (f.t() + DT / 2 - stop)), 0, 5, "AUTO", true);
        }
        double descent = f.t();
        for (double alt = 5; alt > 0; ) {
            alt = Math.max(0, 5 - 0.5 * (f.t() + DT - descent));
            f.fly(0, 0, alt, "AUTO", true);
        }
        double touchdown = f.t();
        while (f.t() < touchdown + 2) {
            f.fly(0, 0, 0, "AUTO", true);
        }
        return f.fly(0, 0, 0, "AUTO", false);
    }

    private static List<double[]> northTo(double northM) {
        return List.of(new double[] {0, 0}, new double[] {0, northM});
    }

    @Test
    void aStraightFlightSplitsIntoPhasesThatAddUpToTheTotal() {
        Flight flight = straight(t -> Math.min(10, t), 110); // 1 m/s² to 10 m/s
        FlightPhases f = PhaseSplitter.split(new FlightTrack(flight.points), northTo(flight.north + 40), 10,
                Double.NaN);

        assertThat(f.takeOffS()).isCloseTo(1.8, within(0.11)); // 0.2 m → 4.75 m at 2.5 m/s
        assertThat(f.accelerationS()).isCloseTo(9.5, within(0.11)); // the window's mean on a ramp is its middle
        // the 1 s window reads the brake's onset 0.15 s early: mean 9.5 m/s at 0.053 s before it
        assertThat(f.cruiseS()).singleElement().satisfies(c -> assertThat(c).isCloseTo(100.45, within(0.11)));
        assertThat(f.turns()).isEmpty();
        // 10 → 0.5 m/s at 5 m/s² is 1.9 s; the window's mean is 0.5 m/s 0.053 s after the stop
        assertThat(f.decelerationS()).isCloseTo(2.106, within(0.11));
        assertThat(f.descentS()).isCloseTo(9.8 - 0.053, within(0.11)); // 5 m → 0.1 m at 0.5 m/s from the stop
        assertThat(f.touchdownToDisarmS()).isCloseTo(2.2, within(0.21));
        double sum = f.accelerationS() + f.cruiseS().get(0) + f.decelerationS() + f.descentS()
                + f.touchdownToDisarmS();
        assertThat(sum).isCloseTo(f.totalS(), within(1e-9));
    }

    @Test
    void theRunsFlightTimeSetsWhereTheTestStarted() {
        List<FlightTrack.Point> p = straight(t -> Math.min(10, t), 60).points;
        double autoToDisarm = PhaseSplitter.split(new FlightTrack(p), northTo(1000), 10, Double.NaN).totalS();
        FlightPhases f = PhaseSplitter.split(new FlightTrack(p), northTo(1000), 10, autoToDisarm + 1.5);
        // the test started 1.5 s before the first report in AUTO: the commands, then the HEARTBEAT that shows AUTO
        assertThat(f.totalS()).isCloseTo(autoToDisarm + 1.5, within(1e-9));
        assertThat(f.accelerationS()).isCloseTo(9.5 + 1.5, within(0.11));
    }

    @Test
    void aTurnIsTheTimeBelowCruiseAroundTheWaypointAndItsCutTheClosestApproach() {
        // AUTO at 10 m/s north, then over 6 s a turn east that dips to 6 m/s (10 − 4 sin², no jerk), then east again
        Flight f = new Flight();
        while (f.north < 480) {
            f.fly(10, 0, 5, "AUTO", true);
        }
        double turn = f.t();
        while (f.t() < turn + 6) {
            double phase = Math.PI * (f.t() + DT / 2 - turn) / 6;
            f.fly(10 - 4 * Math.pow(Math.sin(phase), 2), Math.PI / 4 * (1 - Math.cos(phase)), 5, "AUTO", true);
        }
        double corner = f.north; // the new leg runs east along it: the waypoint is where the two legs meet
        while (f.east < 800) {
            f.fly(10, Math.PI / 2, 5, "AUTO", true);
        }
        for (double alt = 5; alt >= 0; alt -= 0.05) {
            f.fly(0, 0, alt, "AUTO", true);
        }
        f.fly(0, 0, 0, "AUTO", false);

        FlightPhases phases = PhaseSplitter.split(new FlightTrack(f.points), List.of(new double[] {0, 0},
                new double[] {0, corner}, new double[] {1000, corner}), 10, Double.NaN);

        assertThat(phases.cruiseS()).hasSize(2);
        assertThat(phases.turns()).singleElement().satisfies(t -> {
            // below 9.5 m/s while sin² > 1/8: 6 s · (1 − 2 asin(√(1/8)) / π)
            assertThat(t.durationS()).isCloseTo(6 * (1 - 2 * Math.asin(Math.sqrt(0.125)) / Math.PI), within(0.21));
            assertThat(t.cornerCutM()).isEqualTo(f.points.stream().mapToDouble(x -> Math.hypot(x.eastM(),
                    x.northM() - corner)).min().orElseThrow()).isBetween(5.0, 10.0);
        });
    }

    /**
     * A SITL-like track through the results folder's reading: its reported speed 1 % under the speed its positions
     * fly (as SITL's EKF velocity reads at times), positions rounded to GLOBAL_POSITION_INT's 1e-7°, time_boot_ms
     * moving on every other report. The phases are those of the positions: the 95 % crossings of the speed flown.
     */
    @Test
    void phasesAreCutOnTheSpeedThePositionsFlyNotTheReportedOne() {
        // SITL's slow approach to cruise: 9.5 m/s at 20 s; then a 35° turn dipping to 9.55 m/s, over its threshold
        DoubleUnaryOperator approach = t -> 10 * (1 - Math.exp(-t / 20 * Math.log(20)));
        Flight f = new Flight();
        List<Double> speeds = new ArrayList<>();
        while (f.t() < 2) {
            f.fly(0, 0, f.t() * 2.5, "GUIDED", true);
            speeds.add(0.0);
        }
        double auto = f.t();
        while (f.t() < auto + 60) {
            double v = approach.applyAsDouble(f.t() + DT / 2 - auto);
            f.fly(v, 0, 5, "AUTO", true);
            speeds.add(v);
        }
        double corner = f.north + 20;
        double turn = f.t();
        while (f.t() < turn + 4) {
            double phase = Math.PI * (f.t() + DT / 2 - turn) / 4;
            double v = 10 - 0.45 * Math.sin(phase);
            f.fly(v, Math.toRadians(35) * (1 - Math.cos(phase)) / 2, 5, "AUTO", true);
            speeds.add(v);
        }
        while (f.t() < turn + 40) {
            f.fly(10, Math.toRadians(35), 5, "AUTO", true);
            speeds.add(10.0);
        }
        for (double alt = 5; alt >= 0; alt -= 0.05) {
            f.fly(0, 0, alt, "AUTO", true);
            speeds.add(0.0);
        }
        f.fly(0, 0, 0, "AUTO", false);
        speeds.add(0.0);
        GeoPoint origin = new GeoPoint(39.48, -0.35, 0);
        List<TrackSample> samples = new ArrayList<>();
        for (int i = 0; i < f.points.size(); i++) {
            FlightTrack.Point p = f.points.get(i);
            double lat = origin.latDeg() + Math.toDegrees(p.northM() / Geodesy.EARTH_RADIUS_M);
            double lon = origin.lonDeg() + Math.toDegrees(p.eastM() / Geodesy.EARTH_RADIUS_M
                    / Math.cos(Math.toRadians(origin.latDeg())));
            samples.add(new TrackSample(p.ownS(), Math.round(lat * 1e7) / 1e7, Math.round(lon * 1e7) / 1e7,
                    p.altM(), 0, 0, 0.99 * speeds.get(i), 0, p.mode(), p.armed(), (i - i % 2) * DT));
        }
        double[] far = {f.east + 400 * Math.sin(Math.toRadians(35)), f.north + 400 * Math.cos(Math.toRadians(35))};

        FlightPhases phases = PhaseSplitter.split(FlightTrack.of(samples, origin), List.of(new double[] {0, 0},
                new double[] {0, corner}, far), 10, Double.NaN);

        // on the reported speed, the acceleration would read 1.4 s longer and the turn 1.2 s long
        assertThat(phases.accelerationS()).isCloseTo(20, within(0.11));
        assertThat(phases.turns()).singleElement().satisfies(t -> assertThat(t.durationS()).isZero());
    }

    @Test
    void theSpeedFlownIsTheMeanVelocityOverTheSecondAboutEachReport() {
        // 10 m/s north, a stop at 5 m/s² and a drift back south at 1.5 m/s, as SITL after a hard stop
        Flight f = new Flight();
        for (int i = 0; i < 30; i++) {
            f.fly(10, 0, 5, "AUTO", true);
        }
        for (int i = 0; i < 20; i++) {
            f.fly(10 - 5 * (i + 0.5) * DT, 0, 5, "AUTO", true);
        }
        for (int i = 0; i < 20; i++) {
            f.fly(Math.min(1.5, 5 * (i + 0.5) * DT), Math.PI, 5, "AUTO", true);
        }
        double[] v = PhaseSplitter.flownSpeeds(f.points);
        assertThat(v[0]).isCloseTo(10, within(1e-9)); // the window cut short at the ends
        assertThat(v[20]).isCloseTo(10, within(1e-9));
        assertThat(v[49]).isLessThan(PhaseSplitter.STOPPED_MPS); // turning round: stopped, though it moved
        assertThat(v[65]).isCloseTo(1.5, within(1e-9));
        assertThat(PhaseSplitter.flownSpeeds(List.of(f.points.get(0)))).containsExactly(0.0);
    }

    @Test
    void aTrackWithoutAPhaseSaysWhichIsMissing() {
        List<FlightTrack.Point> hover = List.of(new FlightTrack.Point(0, 0, 0, 5, "GUIDED", true),
                new FlightTrack.Point(1, 0, 0, 5, "GUIDED", true));
        assertThatThrownBy(() -> PhaseSplitter.split(new FlightTrack(hover), northTo(100), 10, Double.NaN))
                .hasMessage("never in AUTO");
        Flight slow = new Flight().fly(0, 0, 5, "AUTO", true).fly(1, 0, 5, "AUTO", true).fly(0, 0, 5, "AUTO", false);
        assertThatThrownBy(() -> PhaseSplitter.split(new FlightTrack(slow.points), northTo(100), 10, Double.NaN))
                .hasMessage("never at 95 % of 10.0 m/s");
    }
}
