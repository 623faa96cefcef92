package org.collisionsim.battery;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.LinkedHashMap;
import java.util.stream.Stream;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.clock.ClockMode;
import org.collisionsim.experiment.PluginSources;
import org.collisionsim.experiment.ProtocolCatalog;
import org.collisionsim.api.Protocol;
import org.collisionsim.experiment.Experiment;
import org.collisionsim.experiment.ExperimentConfig;
import org.collisionsim.experiment.RunSpec;
import org.collisionsim.experiment.VehicleOptions;
import org.collisionsim.link.LinkModels;
import org.collisionsim.api.InputException;
import org.collisionsim.mission.Scenario;
import org.collisionsim.mission.ScenarioLoader;
import org.collisionsim.report.AtomicFiles;
import org.collisionsim.vehicle.Wind;

/**
 * Every run of a battery, written as plan.json before any of them flies: scenario × {with, without} × seeds, and
 * the options they share. Whoever executes a run (this JVM, a Slurm task on another node) builds it from the plan
 * alone, and the report is built from the plan and whatever run folders exist.
 *
 * @param runsPerScenario seeds per scenario: firstSeed, firstSeed + 1, ...
 * @param protocol        the protocol plug-in flown "with avoidance" (the runs without fly "none")
 * @param protocolJars    the jars of plug-ins that loaded, absolute, found again by whoever runs a run
 * @param pluginWarnings  the broken jars of the protocols folder that were skipped, one line each: every run's
 *                        warnings begin with them
 * @param protocolFile    the protocol's and the medium's parameters, relative to the battery folder (written beside
 *                        plan.json)
 * @param configDir       the installation's config/ folder, absolute
 * @param sitlBinary      the arducopter binary, absolute, or null on the emulator
 * @param clock           "virtual" or "scaled" ({@link ClockMode#label()}); speedup matters only when scaled
 * @param wind            {@code --wind}'s notation
 * @param gpsNoiseM       {@code --gps-noise}
 * @param vehicles        how the runs reach their vehicles (addresses, MAVProxy, the VMs)
 */
public record BatteryPlan(int version, String backend, double speedup, String clock, double minAltitudeM, String link,
                          String protocol, List<String> protocolJars, List<String> pluginWarnings,
                          String protocolFile, String configDir, String sitlBinary, double startJitterS, String wind, double gpsNoiseM,
                          PlanVehicles vehicles,
                          int runsPerScenario, long firstSeed, List<PlannedRun> runs) {

    public static final String FILE = "plan.json";
    public static final String PROTOCOL_FILE = "protocol.properties";
    private static final int VERSION = 4;
    /** The runs without avoidance. */
    private static final String NO_PROTOCOL = "none";
    private static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    public BatteryPlan {
        protocolJars = List.copyOf(protocolJars);
        pluginWarnings = pluginWarnings == null ? List.of() : List.copyOf(pluginWarnings); // plans written before
        runs = List.copyOf(runs);
    }

    /** The shared options of a battery, as the command line gave them. */
    public record Options(String backend, double speedup, ClockMode clock, double minAltitudeM, String link, String protocol,
                          List<Path> protocolJars, List<String> pluginWarnings, Path configDir, Path sitlBinary, Duration startJitter, Wind wind,
                          double gpsNoiseM, VehicleOptions vehicles) {
    }

    /** {@code --runs}: 1..100000 seeds per scenario. */
    public static int checkRuns(long runs) throws InputException {
        if (runs < 1 || runs > 100_000) {
            throw new InputException("--runs: must be 1..100000, got " + runs);
        }
        return (int) runs;
    }

    /**
     * Every scenario folder of {@code dir}, sorted, each loaded once so that bad input fails (one line naming the
     * file) before anything runs.
     */
    public static List<Path> scenarioFolders(Path dir, double minAltitudeM) throws InputException {
        if (!Files.isDirectory(dir)) {
            throw new InputException(dir, "not a folder of scenarios");
        }
        List<Path> folders;
        try (Stream<Path> s = Files.list(dir)) {
            folders = s.filter(Files::isDirectory).sorted().toList();
        } catch (IOException e) {
            throw new InputException(dir, "cannot list the folder: " + e.getMessage());
        }
        if (folders.isEmpty()) {
            throw new InputException(dir, "holds no scenario folder");
        }
        ScenarioLoader loader = new ScenarioLoader();
        for (Path f : folders) {
            loader.load(f, minAltitudeM, null);
        }
        return folders;
    }

    /** The most drones any of these scenarios flies (how many VMs a battery needs). */
    public static int mostDrones(List<Path> scenarioDirs, double minAltitudeM) throws InputException {
        ScenarioLoader loader = new ScenarioLoader();
        int most = 0;
        for (Path f : scenarioDirs) {
            most = Math.max(most, loader.load(f, minAltitudeM, null).droneCount());
        }
        return most;
    }

    /** Each scenario with and without avoidance for seeds firstSeed .. firstSeed + runs − 1. */
    public static BatteryPlan of(List<Path> scenarioDirs, Options o, int runsPerScenario, long firstSeed) {
        List<PlannedRun> runs = new ArrayList<>();
        for (Path dir : scenarioDirs) {
            String name = dir.getFileName().toString();
            for (int i = 0; i < runsPerScenario; i++) {
                long seed = firstSeed + i;
                // one seed: the layout of the battery before Monte-Carlo runs, name/with-avoidance
                String base = runsPerScenario == 1 ? name : name + "/seed-" + seed;
                for (boolean protocol : new boolean[] {true, false}) {
                    runs.add(new PlannedRun(runs.size(), name, dir.toAbsolutePath().normalize().toString(), protocol,
                            seed, base + (protocol ? "/with-avoidance" : "/without-avoidance")));
                }
            }
        }
        return new BatteryPlan(VERSION, o.backend(), o.speedup(), o.clock().label(), o.minAltitudeM(), o.link(), o.protocol(),
                o.protocolJars().stream().map(j -> j.toAbsolutePath().normalize().toString()).toList(),
                o.pluginWarnings(), PROTOCOL_FILE,
                o.configDir().toAbsolutePath().normalize().toString(),
                o.sitlBinary() == null ? null : o.sitlBinary().toAbsolutePath().toString(),
                o.startJitter().toMillis() / 1000.0, o.wind().spec(), o.gpsNoiseM(), PlanVehicles.of(o.vehicles()), runsPerScenario, firstSeed, runs);
    }

    /** Writes plan.json and the protocol parameters into the battery folder (each atomically). */
    public void write(Path batteryDir, Protocol protocol, MediumConfig medium) throws IOException {
        Map<String, String> values = new LinkedHashMap<>(medium.toProperties());
        protocol.parameters().forEach(values::putIfAbsent);
        AtomicFiles.write(batteryDir.resolve(protocolFile), w -> {
            w.write("# The protocol (" + protocol.name() + ") and medium parameters of every run of this battery "
                    + "(see plan.json).\n");
            for (var e : values.entrySet()) {
                w.write(e.getKey() + " = " + e.getValue() + "\n");
            }
        });
        AtomicFiles.write(batteryDir.resolve(FILE), w -> JSON.writeValue(w, this));
    }

    /** Reads a battery folder's plan.json; a missing or unreadable one is bad input. */
    public static BatteryPlan read(Path batteryDir) throws InputException {
        Path file = batteryDir.resolve(FILE);
        if (!Files.isRegularFile(file)) {
            throw new InputException(file, "no battery plan here (written by 'collisionsim battery')");
        }
        try {
            BatteryPlan plan = JSON.readValue(file.toFile(), BatteryPlan.class);
            if (plan.version() != VERSION) {
                throw new InputException(file, "plan version " + plan.version() + ", this program reads "
                        + VERSION);
            }
            return plan;
        } catch (IOException e) {
            throw new InputException(file, "not a battery plan: " + e.getMessage().lines().findFirst().orElse(""));
        }
    }

    public PlannedRun run(int index) throws InputException {
        if (index < 0 || index >= runs.size()) {
            throw new InputException("INDEX: the plan has runs 0.." + (runs.size() - 1) + ", got " + index);
        }
        return runs.get(index);
    }

    /** Everything the run needs, from the plan alone. */
    public RunSpec spec(PlannedRun r, Path batteryDir) throws InputException {
        Scenario scenario = new ScenarioLoader().load(Path.of(r.scenarioDir()), minAltitudeM, null);
        ExperimentConfig config = ExperimentConfig.defaults(scenario.droneCount(), speedup, minAltitudeM, r.seed())
                .withDisturbances(Duration.ofMillis(Math.round(startJitterS * 1000)), Wind.parse("wind", wind))
                .withClock(ClockMode.ofLabel(clock)).withGpsNoise(gpsNoiseM);
        Path file = batteryDir.resolve(protocolFile);
        ProtocolCatalog catalog = ProtocolCatalog.load(PluginSources.only(protocolJars.stream().map(Path::of)
                .toList()));
        Protocol flown = r.protocol() ? catalog.find(protocol).configure(file) : catalog.find(NO_PROTOCOL).configure(null);
        return new RunSpec(scenario, backend, config, sitlBinary == null ? null : Path.of(sitlBinary),
                Path.of(configDir), batteryDir.resolve(r.folder()), flown, MediumConfig.load(file),
                LinkModels.parse(link), r.protocol() ? Experiment.CollisionPolicy.STOP : Experiment.CollisionPolicy.RECORD)
                .withVehicles(vehicles.options()).withWarnings(pluginWarnings);
    }

    /** A run is done once its summary.json exists (written atomically at the end of the run). */
    public boolean done(PlannedRun r, Path batteryDir) {
        return Files.isRegularFile(batteryDir.resolve(r.folder()).resolve("summary.json"));
    }

    /** The runs without results yet: what a resumed battery runs. */
    public List<PlannedRun> missing(Path batteryDir) {
        return runs.stream().filter(r -> !done(r, batteryDir)).toList();
    }
}
