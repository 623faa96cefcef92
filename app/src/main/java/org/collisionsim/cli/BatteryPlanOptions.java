package org.collisionsim.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.battery.BatteryPlan;
import org.collisionsim.clock.ClockMode;
import org.collisionsim.experiment.VehicleOptions;
import org.collisionsim.api.InputException;
import org.collisionsim.mission.ScenarioLoader;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** The options of a new battery ({@code battery}, {@code bench battery}): how to fly, how many seeds, where. */
final class BatteryPlanOptions {

    @Mixin
    FlightOptions flight;

    @Mixin
    ExecutorOptions executor;

    @Option(names = "--runs", paramLabel = "N", defaultValue = "1",
            description = "Seeds per scenario: --seed, --seed + 1, ... (default ${DEFAULT-VALUE}).")
    int runs;

    /** The command this is mixed into: where warnings go. */
    @Spec(Spec.Target.MIXEE)
    CommandSpec mixee;

    /** The executor, its options checked. */
    BatteryExecution execution() throws InputException {
        BatteryExecution execution = new BatteryExecution(executor);
        execution.check();
        return execution;
    }

    /** Checks everything, then writes the plan of a new battery into outDir (which must not hold one). */
    BatteryPlan plan(Path dir, Path outDir) throws InputException, IOException {
        return plan(dir, outDir, flight.clock(), flight.speedup());
    }

    /** As above, on the given clock (bench battery's side-by-side run on the scaled clock). */
    BatteryPlan plan(Path dir, Path outDir, ClockMode clock, double speedup) throws InputException, IOException {
        flight.checkBackend();
        VehicleOptions vehicles = flight.vehicles();
        new BatteryExecution(executor).checkFor(flight.backend, vehicles.controllerUdp().getPort());
        if (flight.mavlinkFault != null) {
            throw new InputException("--mavlink-fault: injected in single runs ('collisionsim run'), not batteries");
        }
        BatteryPlan.checkRuns(runs);
        List<Path> scenarios = BatteryPlan.scenarioFolders(dir, flight.minAltitudeM());
        MediumConfig medium = flight.medium();
        for (Path scenario : scenarios) {
            flight.checkStarts(new ScenarioLoader().load(scenario, flight.minAltitudeM(), null), medium,
                    mixee.commandLine().getErr());
        }
        if (vehicles.vagrant() != null) {
            vehicles.vagrant().checkFleetFor(BatteryPlan.mostDrones(scenarios, flight.minAltitudeM()));
        }
        if (Files.exists(outDir.resolve(BatteryPlan.FILE))) {
            throw new InputException(outDir, "already holds a battery (plan.json); continue it with "
                    + "'collisionsim battery-resume " + outDir + "' or choose another --out");
        }
        BatteryPlan plan = BatteryPlan.of(scenarios, new BatteryPlan.Options(flight.backend, speedup,
                clock, flight.minAltitudeM(), flight.linkModel().spec(), flight.protocolName(), flight.catalog().jars(),
                flight.catalog().warnings(), FlightOptions.configDir(), flight.sitlBinary(),
                flight.startJitter(), flight.wind(), flight.gpsNoiseM(), vehicles), runs, flight.seed);
        plan.write(outDir, flight.protocol(), medium);
        System.out.println("collisionsim: battery of " + scenarios.size() + " scenarios × 2 × " + runs + " seeds ("
                + plan.runs().size() + " runs) on " + flight.backend + ", "
                + FlightOptions.pace(clock, speedup) + ", link "
                + flight.link + "; results in " + outDir);
        return plan;
    }
}
