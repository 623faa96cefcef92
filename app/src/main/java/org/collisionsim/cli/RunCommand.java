package org.collisionsim.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.experiment.ConsoleProgress;
import org.collisionsim.experiment.Experiment;
import org.collisionsim.experiment.ExperimentConfig;
import org.collisionsim.experiment.Outcome;
import org.collisionsim.experiment.RunAbandoned;
import org.collisionsim.experiment.Runner;
import org.collisionsim.experiment.RunSpec;
import org.collisionsim.experiment.VehicleOptions;
import org.collisionsim.api.InputException;
import org.collisionsim.mission.Scenario;
import org.collisionsim.mission.ScenarioLoader;
import org.collisionsim.report.RunResult;
import org.collisionsim.report.SummaryText;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code collisionsim run SCENARIO}: one headless experiment, from mission files to landing and results. */
@Command(name = "run", mixinStandardHelpOptions = true,
        description = "Fly one scenario folder and write its results. Exit codes: 0 completed, 2 bad input, "
                + "3 collision, 4 aborted, 5 completed with a protocol failure on a drone.")
final class RunCommand implements Callable<Integer> {

    @Spec
    CommandSpec command;

    @Parameters(paramLabel = "SCENARIO", description = "A scenario folder (mission.kml or *.waypoints/*.plan, "
            + "plus speeds.txt).")
    Path scenarioDir;

    @Mixin
    FlightOptions flight;

    @Option(names = "--drones", paramLabel = "N", description = "How many drones fly (default: one per mission).")
    Integer drones;

    @Option(names = "--out", paramLabel = "DIR", description = "Results folder (default results/<scenario>-<time>/).")
    Path out;

    @Option(names = "--collisions", paramLabel = "stop|record", defaultValue = "stop",
            description = "On a collision, land every drone and end (stop), or only record it (default "
                    + "${DEFAULT-VALUE}).")
    String collisions;

    @Override
    public Integer call() throws Exception {
        RunSpec spec = spec();
        FlightOptions.warn(spec.warnings(), command.commandLine().getErr());
        System.out.println("collisionsim: " + spec.scenario().name() + " with " + spec.experiment().drones()
                + " drones on " + spec.backend() + ", protocol " + spec.protocol().name() + ", " + flight.pace()
                + "; results in " + spec.outDir());
        try (SignalStop signals = new SignalStop()) {
            RunResult result;
            try {
                result = new Runner().run(spec, new ConsoleProgress(System.out, ""), signals.control());
            } catch (RunAbandoned e) {
                System.out.flush();
                command.commandLine().getErr().println("collisionsim: " + e.getMessage());
                command.commandLine().getErr().flush();
                return Outcome.ABORTED.exitCode();
            }
            System.out.println();
            System.out.print(SummaryText.format(result));
            System.out.println("\nResults written to " + spec.outDir());
            System.out.flush();
            return outcomeExitCode(result);
        }
    }

    static int outcomeExitCode(RunResult result) {
        for (Outcome o : Outcome.values()) {
            if (o.label().equals(result.outcome())) {
                return o.exitCode();
            }
        }
        return Outcome.ABORTED.exitCode();
    }

    private RunSpec spec() throws InputException {
        flight.checkBackend();
        Experiment.CollisionPolicy policy = switch (collisions) {
            case "stop" -> Experiment.CollisionPolicy.STOP;
            case "record" -> Experiment.CollisionPolicy.RECORD;
            default -> throw new InputException("--collisions: expected stop or record, got '" + collisions + "'");
        };
        if (drones != null && drones < 1) {
            throw new InputException("--drones: must be at least 1, got " + drones);
        }
        VehicleOptions vehicles = flight.vehicles(); // checked before the results folder is made
        Scenario scenario = new ScenarioLoader().load(scenarioDir, flight.minAltitudeM(), drones);
        MediumConfig medium = flight.medium();
        flight.checkStarts(scenario, medium, command.commandLine().getErr());
        ExperimentConfig config = ExperimentConfig.defaults(scenario.droneCount(), flight.speedup(),
                flight.minAltitudeM(), flight.seed).withDisturbances(flight.startJitter(), flight.wind())
                .withClock(flight.clock()).withMavlinkFaults(flight.mavlinkFaults())
                .withGpsNoise(flight.gpsNoiseM());
        return new RunSpec(scenario, flight.backend, config, flight.sitlBinary(), FlightOptions.configDir(),
                FlightOptions.outDir(out, scenario.name()), flight.protocol(), medium, flight.linkModel(),
                policy).withVehicles(vehicles).withWarnings(flight.catalog().warnings());
    }
}
