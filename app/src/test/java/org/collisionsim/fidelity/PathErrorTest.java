package org.collisionsim.fidelity;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The largest distance between two flights at equal time since each entered AUTO. */
class PathErrorTest {

    /** North at 10 m/s from {@code autoS}, {@code behindM} behind, reporting every {@code stepS}. */
    private static FlightTrack flight(double autoS, double behindM, double stepS) {
        List<FlightTrack.Point> p = new ArrayList<>();
        p.add(new FlightTrack.Point(autoS - 1, 0, 0, 5, "GUIDED", true));
        for (double t = 0; t <= 60; t += stepS) {
            double north = Math.max(0, 10 * t - behindM * Math.min(1, t / 30));
            p.add(new FlightTrack.Point(autoS + t, 0, north, 5, "AUTO", true));
        }
        p.add(new FlightTrack.Point(autoS + 61, 0, 600, 0, "AUTO", false));
        return new FlightTrack(p);
    }

    @Test
    void comparesAtEqualTimeSinceAutoOnEachClock() {
        // the other flight entered AUTO 40 s later on its clock, reports at another rate, and falls 6 m behind
        PathError e = PathError.between(flight(10, 0, 0.1), flight(50, 6, 0.25));
        assertThat(e.largestM()).isCloseTo(6.0, within(0.01));
        assertThat(e.atSinceAutoS()).isBetween(30.0, 60.1);
        assertThat(PathError.between(flight(10, 0, 0.1), flight(50, 0, 0.25)).largestM()).isCloseTo(0, within(1e-6));
    }
}
