package org.collisionsim.report;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Locale;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class FixedPointTest {

    private static String fixed(double v, int decimals) {
        return FixedPoint.append(new StringBuilder(), v, decimals).toString();
    }

    @Test
    void writesWhatStringFormatWritesForTheTracksNumbers() {
        SplittableRandom random = new SplittableRandom(42);
        int[][] columns = {{3, 4000}, {8, 90}, {8, 180}, {2, 500}, {2, 900_000}, {2, 5_000_000}, {1, 360}};
        for (int i = 0; i < 20_000; i++) {
            int[] c = columns[i % columns.length];
            double v = (random.nextDouble() * 2 - 1) * c[1];
            assertThat(fixed(v, c[0])).as("%s with %d decimals", v, c[0])
                    .isEqualTo(String.format(Locale.ROOT, "%." + c[0] + "f", v));
        }
    }

    @Test
    void edgeCases() {
        assertThat(fixed(0, 3)).isEqualTo("0.000");
        assertThat(fixed(2.5, 0)).isEqualTo("3");
        assertThat(fixed(-2.5, 0)).isEqualTo("-3");
        assertThat(fixed(0.05, 3)).isEqualTo("0.050");
        assertThat(fixed(-0.0001, 2)).as("no negative zero").isEqualTo("0.00");
        assertThat(fixed(39.48002291664762, 8)).isEqualTo("39.48002292");
        assertThat(fixed(-0.349832986208919, 8)).isEqualTo("-0.34983299");
        assertThat(fixed(Double.NaN, 2)).isEqualTo("NaN");
        assertThat(fixed(Double.NEGATIVE_INFINITY, 2)).isEqualTo("-Infinity");
        assertThat(fixed(1e300, 2)).isEqualTo("1.0E300");
    }
}
