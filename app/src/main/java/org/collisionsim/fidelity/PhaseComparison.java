package org.collisionsim.fidelity;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * One drone's phases on the reference (SITL) and on the emulator side by side, each with the bound the emulator is
 * held to (issue 19): a phase within 2 % or 1 s, whichever is larger; the total within 1 %; a turn's corner cut
 * within 2 m.
 *
 * @param rows in flight order, the total last
 */
public record PhaseComparison(List<Row> rows) {

    static final double PHASE_FRACTION = 0.02;
    static final double PHASE_FLOOR_S = 1.0;
    static final double TOTAL_FRACTION = 0.01;
    static final double CORNER_M = 2.0;

    /**
     * One compared quantity.
     *
     * @param unit  "s" or "m"
     * @param bound the largest difference allowed, in {@code unit}
     */
    public record Row(String name, double reference, double emulator, String unit, double bound) {

        public boolean within() {
            return Math.abs(emulator - reference) <= bound;
        }

        /** One line of the side-by-side table. */
        public String format() {
            double diff = emulator - reference;
            String pct = reference == 0 || "m".equals(unit) ? "" : String.format(Locale.ROOT, "%+6.1f %%",
                    100 * diff / reference);
            return String.format(Locale.ROOT, "  %-24s %8.1f %s %8.1f %s %+7.1f %s %8s  %s", name, reference, unit,
                    emulator, unit, diff, unit, pct, within() ? "ok" : "OVER (±" + round(bound) + " " + unit + ")");
        }

        private static String round(double v) {
            return String.format(Locale.ROOT, "%.1f", v);
        }
    }

    public PhaseComparison {
        rows = List.copyOf(rows);
    }

    public static PhaseComparison of(FlightPhases reference, FlightPhases emulator) {
        List<Row> rows = new ArrayList<>();
        rows.add(phase("take-off", reference.takeOffS(), emulator.takeOffS()));
        rows.add(phase("acceleration to cruise", reference.accelerationS(), emulator.accelerationS()));
        int legs = Math.min(reference.cruiseS().size(), emulator.cruiseS().size());
        for (int i = 0; i < legs; i++) {
            rows.add(phase("cruise, leg " + (i + 1), reference.cruiseS().get(i), emulator.cruiseS().get(i)));
            if (i < reference.turns().size() && i < emulator.turns().size()) {
                FlightPhases.Turn r = reference.turns().get(i);
                FlightPhases.Turn e = emulator.turns().get(i);
                rows.add(phase("turn at waypoint " + (i + 2), r.durationS(), e.durationS()));
                rows.add(new Row("  its corner cut", r.cornerCutM(), e.cornerCutM(), "m", CORNER_M));
            }
        }
        rows.add(phase("deceleration", reference.decelerationS(), emulator.decelerationS()));
        rows.add(phase("descent", reference.descentS(), emulator.descentS()));
        rows.add(phase("touchdown to disarm", reference.touchdownToDisarmS(), emulator.touchdownToDisarmS()));
        rows.add(new Row("total (flight time)", reference.totalS(), emulator.totalS(), "s",
                TOTAL_FRACTION * reference.totalS()));
        return new PhaseComparison(rows);
    }

    private static Row phase(String name, double reference, double emulator) {
        return new Row(name, reference, emulator, "s", Math.max(PHASE_FLOOR_S, PHASE_FRACTION * reference));
    }

    public boolean within() {
        return rows.stream().allMatch(Row::within);
    }

    /** The header of {@link Row#format()}'s columns. */
    public static String header(String reference) {
        return String.format(Locale.ROOT, "  %-24s %10s %10s %9s %8s", "phase", reference, "emulator", "diff", "");
    }
}
