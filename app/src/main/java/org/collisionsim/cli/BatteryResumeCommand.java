package org.collisionsim.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.Callable;
import org.collisionsim.battery.BatteryPlan;
import org.collisionsim.battery.BatteryResults;
import org.collisionsim.battery.PlannedRun;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code collisionsim battery-resume DIR}: the runs of DIR's plan that have no results yet, then the report. */
@Command(name = "battery-resume", mixinStandardHelpOptions = true,
        description = "Continue a battery: run (or submit) only the runs of DIR/plan.json without a summary.json "
                + "(and with --retry-aborted the aborted ones), then report as 'battery' does.")
final class BatteryResumeCommand implements Callable<Integer> {

    @Parameters(paramLabel = "DIR", description = "A battery's results folder (holding plan.json).")
    Path dir;

    @Mixin
    ExecutorOptions executor;

    @Option(names = "--retry-aborted",
            description = "Also fly again the runs that were aborted (a drone lost on a loaded machine, say).")
    boolean retryAborted;

    @Override
    public Integer call() throws Exception {
        BatteryExecution execution = new BatteryExecution(executor);
        execution.check();
        BatteryPlan plan = BatteryPlan.read(dir);
        execution.checkFor(plan.backend(), plan.vehicles().port());
        List<PlannedRun> missing = new ArrayList<>(plan.missing(dir));
        if (retryAborted) {
            missing.addAll(BatteryResults.collect(plan, dir).aborted(dir));
            missing.sort(Comparator.comparingInt(PlannedRun::index));
        }
        System.out.println("collisionsim: " + missing.size() + " of " + plan.runs().size() + " runs to go in " + dir);
        if (missing.isEmpty()) {
            return BatteryExecution.report(plan, dir);
        }
        return execution.execute(plan, dir, missing);
    }
}
