package org.collisionsim.battery;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.collisionsim.experiment.Outcome;
import org.collisionsim.report.BatteryReport;
import org.collisionsim.report.BatteryStatistics;
import org.collisionsim.report.ReportWriter;
import org.collisionsim.report.RunResult;

/**
 * What a battery folder holds so far: every planned run's summary.json that exists, grouped by scenario and seed.
 * The same for a battery run here and one run as a Slurm array, finished or not.
 *
 * @param missing the runs without a (readable) summary.json, one label each
 */
public record BatteryResults(BatteryPlan plan, List<BatteryReport.ScenarioRuns> scenarios, List<String> missing) {

    public static BatteryResults collect(BatteryPlan plan, Path batteryDir) {
        ReportWriter reader = new ReportWriter();
        Map<String, Map<Long, RunResult[]>> byScenario = new LinkedHashMap<>();
        List<String> missing = new ArrayList<>();
        for (PlannedRun r : plan.runs()) {
            RunResult[] pair = byScenario.computeIfAbsent(r.scenario(), k -> new LinkedHashMap<>())
                    .computeIfAbsent(r.seed(), k -> new RunResult[2]);
            if (!plan.done(r, batteryDir)) {
                missing.add(r.label());
                continue;
            }
            try {
                pair[r.protocol() ? 0 : 1] = reader.read(batteryDir.resolve(r.folder()).resolve("summary.json"));
            } catch (IOException e) {
                missing.add(r.label() + " (unreadable summary.json: " + e.getMessage() + ")");
            }
        }
        List<BatteryReport.ScenarioRuns> scenarios = new ArrayList<>();
        byScenario.forEach((name, seeds) -> {
            List<BatteryStatistics.SeedPair> pairs = new ArrayList<>();
            seeds.forEach((seed, p) -> pairs.add(new BatteryStatistics.SeedPair(seed, p[0], p[1])));
            scenarios.add(new BatteryReport.ScenarioRuns(name, pairs));
        });
        return new BatteryResults(plan, scenarios, missing);
    }

    /** The planned runs whose results say they were aborted (what {@code battery-resume --retry-aborted} adds). */
    public List<PlannedRun> aborted(Path batteryDir) {
        ReportWriter reader = new ReportWriter();
        List<PlannedRun> out = new ArrayList<>();
        for (PlannedRun r : plan.runs()) {
            if (plan.done(r, batteryDir)) {
                try {
                    if (reader.read(batteryDir.resolve(r.folder()).resolve("summary.json")).outcome()
                            .equals("aborted")) {
                        out.add(r);
                    }
                } catch (IOException unreadable) {
                    // listed as missing by collect, and run again as such
                }
            }
        }
        return out;
    }

    /**
     * {@code battery}'s exit code: 4 if a run was aborted, else 3 if a run with avoidance collided, else 5 if the
     * protocol failed on a drone of a run, else 0 (the order of {@code run}'s outcomes).
     */
    public int exitCode() {
        boolean aborted = false;
        boolean collided = false;
        boolean protocolFailed = false;
        for (BatteryReport.ScenarioRuns s : scenarios) {
            for (BatteryStatistics.SeedPair p : s.pairs()) {
                for (RunResult r : new RunResult[] {p.withAvoidance(), p.withoutAvoidance()}) {
                    if (r != null) {
                        aborted |= r.outcome().equals(Outcome.ABORTED.label());
                        collided |= r.outcome().equals(Outcome.COLLISION.label());
                        protocolFailed |= !r.protocolFailedDrones().isEmpty();
                    }
                }
            }
        }
        return aborted ? Outcome.ABORTED.exitCode() : collided ? Outcome.COLLISION.exitCode()
                : protocolFailed ? Outcome.COMPLETED_WITH_FAILURE.exitCode() : 0;
    }

    public void write(Path batteryDir) throws IOException {
        new BatteryReport().write(scenarios, plan.runsPerScenario(), missing, batteryDir);
    }
}
