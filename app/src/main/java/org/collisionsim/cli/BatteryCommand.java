package org.collisionsim.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.collisionsim.battery.BatteryPlan;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code collisionsim battery DIR}: every scenario folder in DIR with avoidance and without it (protocol off,
 * collisions only recorded), for one seed or many, and the comparison: the thesis-style table for one seed, the
 * statistics over the seeds for more.
 */
@Command(name = "battery", mixinStandardHelpOptions = true,
        description = "Run every scenario folder of DIR with and without avoidance, for --runs seeds from --seed "
                + "on, and write battery.txt and battery.json. Exit code 4 if any run was aborted, else 3 if any run "
                + "with avoidance collided, else 5 if the protocol failed on a drone of any run.")
final class BatteryCommand implements Callable<Integer> {

    @Parameters(paramLabel = "DIR", description = "A folder of scenario folders (e.g. missions/thesis).")
    Path dir;

    @Mixin
    BatteryPlanOptions battery;

    @Option(names = "--out", paramLabel = "DIR", description = "Results folder (default results/battery-<time>/).")
    Path out;

    @Spec
    CommandSpec command;

    @Override
    public Integer call() throws Exception {
        BatteryExecution execution = battery.execution();
        Path outDir = FlightOptions.outDir(out, "battery");
        BatteryPlan plan = battery.plan(dir, outDir);
        FlightOptions.warn(plan.pluginWarnings(), command.commandLine().getErr());
        return execution.execute(plan, outDir, plan.runs());
    }
}
