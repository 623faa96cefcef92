package org.collisionsim.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.collisionsim.battery.BatteryPlan;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/** {@code collisionsim battery-report DIR}: battery.txt/json from whatever run folders of the plan exist. */
@Command(name = "battery-report", mixinStandardHelpOptions = true,
        description = "Write battery.txt and battery.json of DIR from the run folders there so far (a battery run "
                + "here or as a Slurm array, finished or not). Exit codes as 'battery'.")
final class BatteryReportCommand implements Callable<Integer> {

    @Parameters(paramLabel = "DIR", description = "A battery's results folder (holding plan.json).")
    Path dir;

    @Override
    public Integer call() throws Exception {
        return BatteryExecution.report(BatteryPlan.read(dir), dir);
    }
}
