package org.collisionsim.gui;

import java.io.IOException;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.prefs.Preferences;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.battery.BatteryPlan;
import org.collisionsim.clock.ClockMode;
import org.collisionsim.battery.LocalExecutor;
import org.collisionsim.experiment.ProtocolCatalog;
import org.collisionsim.link.LinkModels;
import org.collisionsim.experiment.VehicleOptions;
import org.collisionsim.api.InputException;
import org.collisionsim.protocol.thesis.ProtocolConfig;
import org.collisionsim.protocol.thesis.ProtocolConfigLoader;
import org.collisionsim.report.AtomicFiles;
import org.collisionsim.vehicle.Wind;
import org.collisionsim.vehicle.emulator.EmulatedBackend;
import org.collisionsim.vehicle.sitl.SitlBackend;
import org.collisionsim.vehicle.sitl.SitlBinary;

/**
 * Checks the battery window's form with the command line's loaders and checks (the scenario folders through
 * {@link BatteryPlan#scenarioFolders}, the link through {@link LinkModels}), so a bad value gets the one line
 * {@code battery} would print. Reads files: never call it on the event thread.
 */
final class BatteryCheck {

    /**
     * The battery form as typed; the vehicles (backend, SITL binary, VM folder, address) and the protocol's values
     * are the desktop's configuration's.
     */
    record Form(String folder, String runs, String seed, String jobs, String speedup, String link,
                String minAltitudeM, DesktopSettings desktop, Map<String, String> protocol) {

        Form {
            protocol = Map.copyOf(protocol);
        }

        /** The last battery's values, the desktop's configuration for the rest; as many at once as cores. */
        static Form load(Preferences p, DesktopSettings d) {
            return new Form(p.get("battery.folder", "missions/thesis"), p.get("battery.runs", "1"),
                    p.get("battery.seed", d.seed()), p.get("battery.jobs",
                    Integer.toString(Runtime.getRuntime().availableProcessors())),
                    p.get("battery.speedup", d.speedup()), p.get("battery.link", d.linkOption()),
                    p.get("battery.minAltitudeM", d.minAltitudeM()), d, d.protocol());
        }

        Form withFolder(String f) {
            return new Form(f, runs, seed, jobs, speedup, link, minAltitudeM, desktop, protocol);
        }

        void save(Preferences p) {
            p.put("battery.folder", folder);
            p.put("battery.runs", runs);
            p.put("battery.seed", seed);
            p.put("battery.jobs", jobs);
            p.put("battery.speedup", speedup);
            p.put("battery.link", link);
            p.put("battery.minAltitudeM", minAltitudeM);
        }
    }

    /** A form that passed: the plan's scenarios and options, the seeds, the workers, the protocol's values. */
    record Checked(List<Path> scenarios, BatteryPlan.Options options, int runs, long firstSeed, int jobs,
                   ProtocolConfig protocol) {

        Checked {
            scenarios = List.copyOf(scenarios);
        }

        /** Writes the plan and the protocol's values into the (empty) battery folder, as {@code battery} does. */
        BatteryPlan writePlan(Path dir) throws IOException, InputException {
            Path file = dir.resolve(BatteryPlan.PROTOCOL_FILE);
            AtomicFiles.write(file, w -> {
                for (Map.Entry<String, String> e : ProtocolConfigLoader.toProperties(protocol).entrySet()) {
                    w.write(e.getKey() + " = " + e.getValue() + "\n");
                }
            });
            BatteryPlan plan = BatteryPlan.of(scenarios, options, runs, firstSeed);
            plan.write(dir, ProtocolCatalog.builtIn().find(options.protocol()).configure(file),
                    MediumConfig.load(file));
            return plan;
        }
    }

    private final SettingsCheck settings;
    private final Map<String, String> env;
    private final Path configDir;

    BatteryCheck(SettingsCheck settings, Map<String, String> env, Path configDir) {
        this.settings = settings;
        this.env = env;
        this.configDir = configDir;
    }

    Checked check(Form f) throws InputException {
        String backend = SettingsCheck.checkBackend(f.desktop().backend());
        Path sitl = SitlBackend.NAME.equals(backend) ? SitlBinary.resolve(f.desktop().sitlBinary(), env) : null;
        VehicleOptions vehicles = SettingsCheck.vehicles(f.desktop());
        int runs = BatteryPlan.checkRuns(SettingsCheck.whole("--runs", f.runs(), Long.MIN_VALUE,
                Long.MAX_VALUE));
        long seed = SettingsCheck.whole("--seed", f.seed(), Long.MIN_VALUE, Long.MAX_VALUE);
        // a fleet of VMs flies one run at a time, whatever the field says (the window's line shows it)
        int jobs = LocalExecutor.jobsOn(backend, LocalExecutor.checkJobs(SettingsCheck.whole("--jobs", f.jobs(),
                Long.MIN_VALUE, Long.MAX_VALUE)));
        LocalExecutor.checkPort(vehicles.controllerUdp().getPort(), jobs);
        double speedup = SettingsCheck.positive("--speedup", f.speedup());
        String link = LinkModels.parse(f.link().strip()).spec();
        double minAltitudeM = SettingsCheck.positive("--min-altitude", f.minAltitudeM());
        ProtocolConfig protocol = ProtocolConfigLoader.fromProperties(settings.protocol(SettingsCheck.thesis(f.protocol())));
        if (f.folder().isBlank()) {
            throw new InputException("pick a folder of scenario folders (e.g. missions/thesis)");
        }
        List<Path> scenarios;
        try {
            scenarios = BatteryPlan.scenarioFolders(Path.of(f.folder().strip()), minAltitudeM);
        } catch (InvalidPathException e) {
            throw new InputException("not a valid path: " + e.getInput());
        }
        if (vehicles.vagrant() != null) {
            vehicles.vagrant().checkFleetFor(BatteryPlan.mostDrones(scenarios, minAltitudeM));
        }
        // nobody watches a battery: on the emulator it flies on virtual time, as 'battery' does; vehicles at the
        // speed-up
        ClockMode clock = EmulatedBackend.NAME.equals(backend) ? ClockMode.VIRTUAL : ClockMode.SCALED;
        return new Checked(scenarios, new BatteryPlan.Options(backend, speedup, clock, minAltitudeM, link,
                SettingsCheck.THESIS, List.of(), List.of(), configDir, sitl, Duration.ZERO, Wind.CALM, 0, vehicles), runs, seed, jobs,
                protocol);
    }
}
