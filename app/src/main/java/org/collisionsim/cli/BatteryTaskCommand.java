package org.collisionsim.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.collisionsim.battery.BatteryPlan;
import org.collisionsim.battery.PlannedRun;
import org.collisionsim.battery.RunTask;
import org.collisionsim.experiment.ConsoleProgress;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/** {@code collisionsim battery-task PLAN INDEX}: one run of a plan (what each task of a Slurm array does). */
@Command(name = "battery-task", mixinStandardHelpOptions = true,
        description = "Fly run INDEX of a battery's plan.json into its folder beside the plan, and log it in "
                + "battery.log. Exit codes as 'run' (1 if the run could not start).")
final class BatteryTaskCommand implements Callable<Integer> {

    @Parameters(index = "0", paramLabel = "PLAN", description = "A battery's plan.json (or its folder).")
    Path plan;

    @Parameters(index = "1", paramLabel = "INDEX", description = "The run's index in the plan, from 0.")
    int index;

    @Override
    public Integer call() throws Exception {
        Path dir = Files.isDirectory(plan) ? plan : plan.toAbsolutePath().getParent();
        BatteryPlan p = BatteryPlan.read(dir);
        PlannedRun r = p.run(index);
        System.out.println("collisionsim: " + r.label() + " into " + dir.resolve(r.folder()));
        RunTask.Done done = new RunTask(p, dir).run(r, new ConsoleProgress(System.out, ""));
        if (done.result() == null) {
            System.err.println("collisionsim: " + r.label() + " failed: " + done.failure());
            return Main.EXIT_FAILURE;
        }
        return RunCommand.outcomeExitCode(done.result());
    }
}
