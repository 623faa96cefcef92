package org.collisionsim.protocol.dtn;

import java.util.Arrays;

/** Order statistics of a sample: percentiles by linear interpolation between order statistics (R's type 7). */
final class Latencies {

    private Latencies() {
    }

    /** The {@code p}-th quantile (0 to 1) of {@code values}; NaN for none. */
    static double quantile(double[] values, double p) {
        if (values.length == 0) {
            return Double.NaN;
        }
        double[] sorted = values.clone();
        Arrays.sort(sorted);
        double h = (sorted.length - 1) * p;
        int lo = (int) Math.floor(h);
        int hi = Math.min(sorted.length - 1, lo + 1);
        return sorted[lo] + (h - lo) * (sorted[hi] - sorted[lo]);
    }

    static double mean(double[] values) {
        return values.length == 0 ? Double.NaN : Arrays.stream(values).sum() / values.length;
    }
}
