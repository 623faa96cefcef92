package org.collisionsim.report;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * The validation battery's results: every scenario flown with and without avoidance, in the layout of the thesis
 * tables (per drone: normal / avoiding / total with avoidance / total without / Δt), as battery.txt and
 * battery.json; over many seeds, the statistics of {@link BatteryStatistics} instead of the table.
 */
public final class BatteryReport {

    /** One scenario's pair of runs. */
    public record Entry(String name, RunResult withAvoidance, RunResult withoutAvoidance) {

        /** Flight time with avoidance minus without, per drone id. */
        public Map<Integer, Double> deltaS() {
            Map<Integer, Double> out = new LinkedHashMap<>();
            for (DroneResult d : withAvoidance.drones()) {
                withoutAvoidance.drones().stream().filter(o -> o.id() == d.id()).findFirst()
                        .ifPresent(o -> out.put(d.id(), d.flightTimeS() - o.flightTimeS()));
            }
            return out;
        }
    }

    /** A scenario's seeds, each a pair of runs with and without avoidance (a run not done yet is null). */
    public record ScenarioRuns(String name, List<BatteryStatistics.SeedPair> pairs) {
    }

    public static final String HISTOGRAM = "delta-histogram.png";
    private static final String COMPLETED_WITH_FAILURE = "completed-with-failure";

    private final ObjectMapper json = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
    private final ReportWriter runWriter = new ReportWriter();

    /**
     * battery.txt (one seed: the thesis table; more: the statistics), battery.json (every run and the
     * statistics), and with more than one seed a histogram of Δt per scenario in its folder.
     *
     * @param missing the runs of the plan without results yet, one label each
     */
    public void write(List<ScenarioRuns> scenarios, int runsPerScenario, List<String> missing, Path outDir)
            throws IOException {
        List<BatteryStatistics.Scenario> stats = scenarios.stream()
                .map(s -> BatteryStatistics.of(s.name(), s.pairs())).toList();
        StringBuilder txt = new StringBuilder(runsPerScenario == 1 ? table(entries(scenarios))
                : statisticsTable(stats));
        if (!missing.isEmpty()) {
            txt.append(String.format(Locale.ROOT, "%n%d runs of the plan have no results yet (resume with "
                    + "'collisionsim battery-resume %s'): %s%n", missing.size(), outDir, String.join(", ", missing)));
        }
        AtomicFiles.write(outDir.resolve("battery.txt"), w -> w.write(txt.toString()));
        ObjectNode root = json.createObjectNode();
        root.put("runsPerScenario", runsPerScenario);
        ArrayNode array = root.putArray("scenarios");
        for (int i = 0; i < scenarios.size(); i++) {
            ObjectNode n = array.addObject();
            n.put("name", scenarios.get(i).name());
            ArrayNode seeds = n.putArray("seeds");
            for (BatteryStatistics.SeedPair p : scenarios.get(i).pairs()) {
                ObjectNode sn = seeds.addObject();
                sn.put("seed", p.seed());
                putRun(sn, "withAvoidance", p.withAvoidance());
                putRun(sn, "withoutAvoidance", p.withoutAvoidance());
                if (p.withAvoidance() != null && p.withoutAvoidance() != null) {
                    ObjectNode delta = sn.putObject("deltaS");
                    new Entry(n.get("name").asText(), p.withAvoidance(), p.withoutAvoidance()).deltaS()
                            .forEach((id, d) -> delta.put(Integer.toString(id), round(d)));
                }
            }
            n.set("statistics", json.valueToTree(stats.get(i)));
        }
        root.putPOJO("missing", missing);
        AtomicFiles.write(outDir.resolve("battery.json"), w -> json.writeValue(w, root));
        if (runsPerScenario > 1) {
            for (ScenarioRuns s : scenarios) {
                try {
                    DeltaHistogram.write(s, outDir.resolve(s.name()).resolve(HISTOGRAM));
                } catch (RuntimeException | InternalError e) {
                    // Java2D without a usable font (fontconfig missing): the tables are what matters
                    System.err.println("warning: no Δt histogram for " + s.name() + ": " + e);
                }
            }
        }
    }

    private void putRun(ObjectNode parent, String field, RunResult r) {
        if (r == null) {
            parent.putNull(field);
        } else {
            parent.set(field, runWriter.toJson(r));
        }
    }

    /** The seeds whose two runs are both there, as the thesis table's entries. */
    private static List<Entry> entries(List<ScenarioRuns> scenarios) {
        List<Entry> out = new ArrayList<>();
        for (ScenarioRuns s : scenarios) {
            for (BatteryStatistics.SeedPair p : s.pairs()) {
                if (p.withAvoidance() != null && p.withoutAvoidance() != null) {
                    out.add(new Entry(s.name(), p.withAvoidance(), p.withoutAvoidance()));
                }
            }
        }
        return out;
    }

    /** A table of battery.txt as cells, each formatted as there: what the desktop shows. */
    public record Table(String title, List<String> header, List<List<String>> rows) {
        public Table {
            header = List.copyOf(header);
            rows = rows.stream().map(List::copyOf).toList();
        }

        private String format(String row) {
            StringBuilder sb = new StringBuilder(String.format(Locale.ROOT, row, header.toArray()));
            rows.forEach(r -> sb.append(String.format(Locale.ROOT, row, r.toArray())));
            return sb.toString();
        }
    }

    private static final String THESIS_ROW = "%-22s %5s  %7s %8s %9s %9s %7s  %8s %8s %8s %8s  %s%n";
    private static final String DELTA_ROW = "%-22s %5s %5s  %8s %7s %8s %8s  %-19s %6s  %s%n";
    private static final String RATE_ROW = "%-22s %5s  %-28s %-28s %-18s %-8s %-8s %-14s %s%n";

    /** The tables of battery.txt: one seed, the thesis table; more, the Δt table and the rates table. */
    public static List<Table> tables(List<ScenarioRuns> scenarios, int runsPerScenario) {
        if (runsPerScenario == 1) {
            return List.of(thesisTable(entries(scenarios)));
        }
        List<BatteryStatistics.Scenario> stats = scenarios.stream()
                .map(s -> BatteryStatistics.of(s.name(), s.pairs())).toList();
        return List.of(deltaTable(stats), rateTable(stats));
    }

    /**
     * The Monte-Carlo table: per scenario and drone the Δt over the seeds (mean, standard deviation, range, 95 %
     * confidence interval of the mean, the seed of the largest Δt, emergency landings), then per scenario the
     * collision rates with and without avoidance with their 95 % Wilson intervals, the aborted runs and the runs
     * with avoidance whose protocol failed on a drone.
     */
    public static String statisticsTable(List<BatteryStatistics.Scenario> stats) {
        return deltaTable(stats).format(DELTA_ROW) + String.format(Locale.ROOT, "%n")
                + rateTable(stats).format(RATE_ROW);
    }

    private static Table deltaTable(List<BatteryStatistics.Scenario> stats) {
        List<List<String>> rows = new ArrayList<>();
        for (BatteryStatistics.Scenario s : stats) {
            for (BatteryStatistics.Delta d : s.drones()) {
                rows.add(List.of(s.name(), Integer.toString(d.droneId()), Integer.toString(d.pairs()),
                        seconds(d.meanS(), true), seconds(d.sdS(), false), seconds(d.minS(), true),
                        seconds(d.maxS(), true), "[" + seconds(d.ciLowS(), true) + ", " + seconds(d.ciHighS(), true)
                                + "]", seed(d.worstSeed()), d.emergencyLandings() + "/" + d.withRuns()
                                + (d.emergencySeed() == null ? "" : " (" + d.emergencySeed() + ")")));
            }
        }
        return new Table("Δt per drone over the seeds", List.of("scenario", "drone", "pairs", "mean Δt", "sd",
                "min", "max", "95% CI", "worst", "emergency landings (seed)"), rows);
    }

    private static Table rateTable(List<BatteryStatistics.Scenario> stats) {
        List<List<String>> rows = new ArrayList<>();
        for (BatteryStatistics.Scenario s : stats) {
            rows.add(List.of(s.name(), Integer.toString(s.seeds()), rate(s.collisionsWith()),
                    rate(s.collisionsWithout()), Separations.metres(s.separationsWith().minM()) + " ("
                            + seed(s.collisionsWith().worstSeed()) + ")",
                    Separations.metres(s.separationsWith().horizontalM()),
                    Separations.metres(s.separationsWith().verticalM()),
                    count(s.aborted()), count(s.protocolFailures())));
        }
        return new Table("Collisions, aborted runs and protocol failures per scenario", List.of("scenario", "seeds",
                "collisions w/ (95% CI)", "collisions w/o (95% CI)", "min sep w/ (seed)", "h sep w/", "v sep w/",
                "aborted (seed)",
                "protocol failed (seed)"), rows);
    }

    /** "2/10 (3)": the runs with the event, of how many, and the first seed that had it. */
    private static String count(BatteryStatistics.Rate r) {
        return r.events() + "/" + r.runs() + (r.worstSeed() == null ? "" : " (" + r.worstSeed() + ")");
    }

    private static String rate(BatteryStatistics.Rate r) {
        if (r.runs() == 0) {
            return "n/a";
        }
        return String.format(Locale.ROOT, "%d/%d %.0f%% [%.0f, %.0f]%%", r.events(), r.runs(), 100 * r.rate(),
                100 * r.low(), 100 * r.high());
    }

    private static String seconds(double s, boolean sign) {
        if (Double.isNaN(s)) {
            return "n/a";
        }
        return String.format(Locale.ROOT, sign ? "%+.1f s" : "%.1f s", s);
    }

    private static String seed(Long seed) {
        return seed == null ? "n/a" : Long.toString(seed);
    }

    private static double round(double v) {
        return Math.round(v * 1000) / 1000.0;
    }

    /** The thesis-style table: min:s per cell, one row per scenario and drone. */
    public static String table(List<Entry> entries) {
        return thesisTable(entries).format(THESIS_ROW);
    }

    private static Table thesisTable(List<Entry> entries) {
        List<List<String>> rows = new ArrayList<>();
        for (Entry e : entries) {
            Map<Integer, Double> delta = e.deltaS();
            for (DroneResult d : e.withAvoidance().drones()) {
                double normal = d.stateTimesS().getOrDefault("NORMAL", 0.0);
                double avoiding = d.stateTimesS().entrySet().stream().filter(s -> !s.getKey().equals("NORMAL"))
                        .mapToDouble(Map.Entry::getValue).sum();
                double without = e.withoutAvoidance().drones().stream().filter(o -> o.id() == d.id())
                        .mapToDouble(DroneResult::flightTimeS).findFirst().orElse(Double.NaN);
                rows.add(List.of(e.name(), Integer.toString(d.id()), mmss(normal), mmss(avoiding),
                        mmss(d.flightTimeS()), mmss(without), signed(delta.getOrDefault(d.id(), Double.NaN)),
                        Separations.metres(e.withAvoidance().minSeparationM()),
                        Separations.metres(e.withAvoidance().minHorizontalSeparationM()),
                        Separations.metres(e.withAvoidance().minVerticalSeparationM()),
                        Separations.metres(e.withoutAvoidance().minSeparationM()),
                        outcomes(e) + (d.counters().isEmpty() ? "" : " [" + SummaryText.counters(d) + "]")));
            }
        }
        return new Table("With and without avoidance", List.of("scenario", "drone", "normal", "avoiding",
                "total w/", "total w/o", "delta", "min sep", "h sep", "v sep", "w/o sep", "outcome"), rows);
    }

    private static String outcomes(Entry e) {
        RunResult w = e.withAvoidance();
        // "completed, protocol failed on drone 1": the drones it failed on, rather than the bare label
        String with = (w.outcome().equals(COMPLETED_WITH_FAILURE) ? "completed" : w.outcome())
                + (w.collisions().isEmpty() ? "" : "!")
                + (w.protocolFailedDrones().isEmpty() ? "" : ", protocol failed on " + SummaryText.failedDrones(w));
        String without = e.withoutAvoidance().collisions().isEmpty() ? "no collision w/o"
                : "collision w/o";
        return with + ", " + without;
    }

    private static String mmss(double s) {
        if (Double.isNaN(s)) {
            return "n/a";
        }
        long r = Math.round(s);
        return String.format(Locale.ROOT, "%d:%02d", r / 60, r % 60);
    }

    private static String signed(double s) {
        if (Double.isNaN(s)) {
            return "n/a";
        }
        return (s < 0 ? "-" : "+") + mmss(Math.abs(s));
    }
}
