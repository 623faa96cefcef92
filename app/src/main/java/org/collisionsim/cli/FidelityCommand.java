package org.collisionsim.cli;

import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.Callable;
import org.collisionsim.clock.ClockMode;
import org.collisionsim.experiment.ConsoleProgress;
import org.collisionsim.fidelity.DroneFlights;
import org.collisionsim.fidelity.FidelityReport;
import org.collisionsim.fidelity.FidelityRun;
import org.collisionsim.fidelity.FlightPhases;
import org.collisionsim.fidelity.ReferencePhases;
import org.collisionsim.api.InputException;
import org.collisionsim.mission.Scenario;
import org.collisionsim.mission.ScenarioLoader;
import org.collisionsim.report.ResultsReader;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.Wind;
import org.collisionsim.vehicle.emulator.EmulatedBackend;
import org.collisionsim.vehicle.sitl.SitlBackend;
import org.collisionsim.vehicle.sitl.SitlBinary;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code collisionsim bench fidelity SCENARIO}: the emulator against ArduCopter SITL, phase by phase (issue 19). */
@Command(name = "fidelity", mixinStandardHelpOptions = true,
        description = "Fly a scenario without avoidance on the emulator (virtual time) and on ArduCopter SITL "
                + "($ARDUCOPTER_BIN), and print per drone the phases side by side on each vehicle's own clock, with "
                + "the largest position error at equal time since AUTO. Exit code 0 when every phase is within its "
                + "bound (2 % or 1 s, the total 1 %, corner cuts 2 m), 1 when one is not. See "
                + "docs/emulator-fidelity.md.")
final class FidelityCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(paramLabel = "SCENARIO", description = "A scenario folder.")
    Path scenarioDir;

    @Option(names = "--speedup", paramLabel = "S", defaultValue = "5",
            description = "SITL's speed-up (default ${DEFAULT-VALUE}; its times are read from its own clock).")
    double speedup;

    @Option(names = "--sitl-bin", paramLabel = "PATH", description = "The arducopter binary (default: "
            + "$ARDUCOPTER_BIN).")
    String sitlBin;

    @Option(names = "--sitl-results", paramLabel = "DIR",
            description = "A results folder of SITL flying this scenario, instead of flying it again.")
    Path sitlResults;

    @Option(names = "--reference", paramLabel = "FILE",
            description = "Phases recorded from SITL (--record), instead of SITL: no position error then.")
    Path reference;

    @Option(names = "--record", paramLabel = "FILE", description = "Write SITL's phases to FILE, for --reference.")
    Path record;

    @Option(names = "--wind", paramLabel = "SPEED,DIR[,TURB]",
            description = "The same wind on both (m/s, from DIR degrees; SITL's SIM_WIND_*), for a run flown here; "
                    + "a --sitl-results folder must have been flown in it. Default: calm.")
    String wind;

    @Option(names = "--out", paramLabel = "DIR",
            description = "Where the runs' results go, in emulator/ and sitl/ (default results/fidelity-<scenario>-"
                    + "<time>/).")
    Path out;

    @Override
    public Integer call() throws Exception {
        if (reference != null && (sitlResults != null || record != null)) {
            throw new InputException("--reference: compares with recorded phases; it goes with neither "
                    + "--sitl-results nor --record");
        }
        Scenario scenario = new ScenarioLoader().load(scenarioDir, 5, null);
        Path dir = FlightOptions.outDir(out, "fidelity-" + scenario.name());
        Map<Integer, DroneFlights.Flight> sitlTracks = Map.of();
        Map<Integer, FlightPhases> sitlPhases;
        String name;
        if (reference != null) {
            sitlPhases = ReferencePhases.read(reference);
            name = "recorded";
        } else {
            RunResult sitlRun = sitlResults != null ? new ResultsReader().read(sitlResults).result()
                    : flySitl(scenario, dir.resolve("sitl"));
            if (!scenario.name().equals(sitlRun.scenario())) {
                throw new InputException(sitlResults, "a run of " + sitlRun.scenario() + ", not of "
                        + scenario.name());
            }
            DroneFlights sitl = DroneFlights.of(scenario, sitlRun);
            sitlTracks = sitl.byId();
            sitlPhases = phases("SITL's run", sitl);
            name = "SITL";
            if (record != null) {
                ReferencePhases.write(record, commandLine(scenario), sitlPhases);
            }
        }
        RunResult emulated = new FidelityRun(EmulatedBackend.NAME, ClockMode.VIRTUAL, 1, null,
                FlightOptions.configDir(), wind()).fly(scenario, dir.resolve("emulator"), new ConsoleProgress(System.out,
                "emulator "));
        DroneFlights emulator = DroneFlights.of(scenario, emulated);
        phases("the emulator's run", emulator);
        FidelityReport report = FidelityReport.of(scenario.name(), name, sitlPhases, sitlTracks, emulator);
        spec.commandLine().getOut().print(System.lineSeparator() + report.format());
        spec.commandLine().getOut().flush();
        return report.within() ? 0 : 1;
    }

    /** A run that lacks a phase (aborted, or a drone that never got to cruise) is one line, not a trace. */
    private static Map<Integer, FlightPhases> phases(String run, DroneFlights flights) throws InputException {
        try {
            return flights.phases();
        } catch (IllegalArgumentException e) {
            throw new InputException(run + " cannot be cut into phases: " + e.getMessage());
        }
    }

    private RunResult flySitl(Scenario scenario, Path dir) throws Exception {
        Path binary = SitlBinary.resolve(sitlBin, System.getenv());
        double s = OptionRanges.positive("--speedup", speedup, OptionRanges.MAX_SPEEDUP);
        return new FidelityRun(SitlBackend.NAME, ClockMode.SCALED, s, binary, FlightOptions.configDir(), wind())
                .fly(scenario, dir, new ConsoleProgress(System.out, "sitl "));
    }

    private Wind wind() throws InputException {
        return wind == null ? Wind.CALM : Wind.parse("--wind", wind);
    }

    /** What made a --record file, written into it: the scenario and SITL's pace. */
    private String commandLine(Scenario scenario) {
        return "collisionsim bench fidelity " + scenario.folder() + " --speedup " + speedup
                + (wind != null ? " --wind " + wind : "")
                + (sitlResults != null ? " --sitl-results " + sitlResults : "") + " --record " + record.getFileName();
    }
}
