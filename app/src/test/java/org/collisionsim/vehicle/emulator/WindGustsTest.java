package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.SplittableRandom;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.geo.Geodesy;
import org.collisionsim.vehicle.Wind;
import org.junit.jupiter.api.Test;

/** The emulator's wind: a steady wind compensated with a lag, seeded gusts of the asked size. */
class WindGustsTest {

    private static final double DT = 0.02;

    @Test
    void aSteadyWindIsCompensatedAfterALagAndPushesDownwindMeanwhile() {
        // 6 m/s from the north: the air moves south
        WindGusts w = new WindGusts(new Wind(6, 0, 0), new SplittableRandom(1));
        double[] first = w.step(DT);
        assertThat(first[1]).isCloseTo(-6 * Math.exp(-DT / WindGusts.COMPENSATION_TIME_S), within(1e-9));
        assertThat(first[0]).isCloseTo(0, within(1e-9));
        double south = 0;
        double[] d = first;
        for (int i = 0; i < 1000; i++) {
            south -= d[1] * DT;
            d = w.step(DT);
        }
        assertThat(d[1]).as("compensated after 20 s").isCloseTo(0, within(1e-3));
        // the drift integrates to speed × lag
        assertThat(south).isCloseTo(6 * WindGusts.COMPENSATION_TIME_S, within(0.2));
        w.landed();
        assertThat(w.step(DT)[1]).as("reset on the ground").isCloseTo(first[1], within(1e-9));
    }

    @Test
    void gustsHaveTheAskedSizeAndRepeatWithTheSeed() {
        WindGusts a = new WindGusts(new Wind(0, 0, 2), new SplittableRandom(7));
        WindGusts b = new WindGusts(new Wind(0, 0, 2), new SplittableRandom(7));
        double sumSq = 0;
        int n = 200_000;
        for (int i = 0; i < n; i++) {
            double[] x = a.step(DT);
            assertThat(b.step(DT)).containsExactly(x);
            sumSq += x[0] * x[0];
        }
        double rms = Math.sqrt(sumSq / n);
        // what the lagging compensation leaves of gusts of 2 m/s with a 2 s correlation time
        double expected = 2 * Math.sqrt(WindGusts.COMPENSATION_TIME_S / (WindGusts.COMPENSATION_TIME_S
                + WindGusts.GUST_TIME_S));
        assertThat(rms).isCloseTo(expected, within(0.15));
    }

    @Test
    void aCopterHoldingPositionIsJostledByGustsOnlyWhenThereAreSome() {
        assertThat(maxDeviationWhileHoveringM(Wind.CALM)).isLessThan(0.05);
        assertThat(maxDeviationWhileHoveringM(new Wind(3, 45, 1.5))).isBetween(0.3, 15.0);
    }

    private static double maxDeviationWhileHoveringM(Wind wind) {
        CopterHarness h = new CopterHarness(CopterHarness.HOME, EmulatorOptions.arduCopter357(),
                new WindGusts(wind, new SplittableRandom(3)));
        h.readyAndTakeOff(10);
        h.advanceUntil(() -> h.state().relativeAltM() >= 9.9, 30);
        h.advanceSeconds(10); // GUIDED after the take-off: holds the point
        GeoPoint hold = h.state().position();
        double max = 0;
        for (int i = 0; i < 600; i++) {
            h.advanceSeconds(0.1);
            GeoPoint p = h.state().position();
            max = Math.max(max, Geodesy.distance3dM(hold, p.withAltM(hold.altM())));
        }
        assertThat(h.state().relativeAltM()).as("still hovering").isGreaterThan(9.0);
        return max;
    }
}
