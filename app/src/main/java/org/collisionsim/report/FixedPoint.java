package org.collisionsim.report;

/**
 * Numbers with a fixed count of decimals for the long per-sample files (drone-&lt;id&gt;.csv, tracks.kml). String.format
 * does the same but builds a Formatter and its locale's symbols for every number, which made writing the tracks
 * a quarter of a virtual-time run's CPU. Rounds half away from zero; NaN and infinities as Java writes them.
 */
final class FixedPoint {

    private static final long[] POWERS = {1, 10, 100, 1_000, 10_000, 100_000, 1_000_000, 10_000_000,
        100_000_000};

    private FixedPoint() {
    }

    /** Appends {@code value} with {@code decimals} (0..8) digits after the point. */
    static StringBuilder append(StringBuilder out, double value, int decimals) {
        long scale = POWERS[decimals];
        double scaled = Math.abs(value) * scale;
        if (!Double.isFinite(value) || scaled >= Long.MAX_VALUE) {
            return out.append(value);
        }
        long units = Math.round(scaled);
        if (value < 0 && units != 0) {
            out.append('-');
        }
        out.append(units / scale);
        if (decimals > 0) {
            out.append('.');
            String fraction = Long.toString(units % scale);
            for (int i = fraction.length(); i < decimals; i++) {
                out.append('0');
            }
            out.append(fraction);
        }
        return out;
    }
}
