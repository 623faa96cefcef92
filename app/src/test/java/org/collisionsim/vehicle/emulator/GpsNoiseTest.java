package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class GpsNoiseTest {

    private static final long TENTH_S = 100_000_000L;

    @Test
    void wandersWithTheGivenSpreadButSlowly() {
        GpsNoise gps = new GpsNoise(2.0, new SplittableRandom(3));
        double sum = 0;
        double sumSq = 0;
        double stepSq = 0;
        double[] last = gps.at(0);
        int n = 200_000; // 20 000 s of reports at 10 Hz: hundreds of correlation times
        for (int i = 1; i <= n; i++) {
            double[] e = gps.at(i * TENTH_S);
            sum += e[0];
            sumSq += e[0] * e[0];
            stepSq += Math.pow(e[0] - last[0], 2) + Math.pow(e[1] - last[1], 2);
            last = e;
        }
        double mean = sum / n;
        assertThat(mean).isCloseTo(0, within(0.3));
        assertThat(Math.sqrt(sumSq / n - mean * mean)).isCloseTo(2.0, within(0.3));
        // from one report to the next (0.1 s) it moves some 20 cm (2 m · √(2 · 2 · 0.1 / 30)), not metres
        assertThat(Math.sqrt(stepSq / n)).isBetween(0.15, 0.35);
    }

    @Test
    void withoutNoiseTheFixIsExactAndNothingIsDrawn() {
        SplittableRandom random = new SplittableRandom(5);
        GpsNoise gps = new GpsNoise(0, random);
        assertThat(gps.at(0)).containsExactly(0, 0);
        assertThat(gps.at(TENTH_S)).containsExactly(0, 0);
        assertThat(random.nextLong()).isEqualTo(new SplittableRandom(5).nextLong());
    }

    @Test
    void theSameSeedGivesTheSameErrors() {
        GpsNoise a = new GpsNoise(1.5, new SplittableRandom(9));
        GpsNoise b = new GpsNoise(1.5, new SplittableRandom(9));
        for (int i = 0; i < 100; i++) {
            assertThat(a.at(i * TENTH_S)).containsExactly(b.at(i * TENTH_S));
        }
    }
}
