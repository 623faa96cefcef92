package org.collisionsim.gui;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.experiment.CloseStarts;
import org.collisionsim.experiment.Experiment;
import org.collisionsim.experiment.ExperimentConfig;
import org.collisionsim.experiment.ProtocolCatalog;
import org.collisionsim.experiment.RunSpec;
import org.collisionsim.experiment.VehicleOptions;
import org.collisionsim.link.LinkModel;
import org.collisionsim.link.LinkModels;
import org.collisionsim.api.InputException;
import org.collisionsim.mission.Scenario;
import org.collisionsim.mission.ScenarioLoader;
import org.collisionsim.api.Parameter;
import org.collisionsim.api.Parameters;
import org.collisionsim.api.Protocol;
import org.collisionsim.api.ProtocolFactory;
import org.collisionsim.report.AtomicFiles;
import org.collisionsim.vehicle.emulator.EmulatedBackend;
import org.collisionsim.vehicle.sitl.SitlBackend;
import org.collisionsim.vehicle.sitl.SitlBinary;
import org.collisionsim.vehicle.vagrant.VagrantBackend;
import org.collisionsim.vehicle.vagrant.VagrantOptions;
import org.collisionsim.vehicle.vagrant.VagrantTimeouts;
import org.collisionsim.vehicle.vagrant.VmCommand;

/**
 * Checks what the dialogs hold with the loaders the command line uses, so a bad value gets the same one line
 * ({@link InputException}) the command line would print. Reads files: never call it on the event thread.
 */
public final class SettingsCheck {

    static final String VAGRANT = VagrantBackend.NAME;
    /** The plug-in flown with the protocol on when none is chosen. */
    static final String THESIS = "thesis";
    /** The plug-in a run flies with the protocol off. */
    static final String NONE = "none";
    /** The protocol values of a run, kept in its folder beside the results. */
    private static final String PROTOCOL_FILE = "protocol.properties";

    private final ScenarioLoader loader = new ScenarioLoader();
    private final Map<String, String> env;
    private final ProtocolCatalog catalog;

    /** Without plug-in jars: the program's own plug-ins only. */
    public SettingsCheck(Map<String, String> env) {
        this(env, ProtocolCatalog.builtIn());
    }

    /** @param catalog the plug-ins a run may pick (loaded before the desktop opens: their jars are read) */
    public SettingsCheck(Map<String, String> env, ProtocolCatalog catalog) {
        this.env = env;
        this.catalog = catalog;
    }

    /**
     * A protocol plug-in and values for its parameters and the medium's keys, as a properties file holds them.
     *
     * @param parameters the plug-in's parameters, then those of the medium ({@link Parameters#MEDIUM}) it lacks
     */
    public record ProtocolChoice(ProtocolCatalog catalog, String name, List<Parameter> parameters,
                                 Map<String, String> values) {

        public ProtocolChoice {
            parameters = List.copyOf(parameters);
            values = Collections.unmodifiableMap(new LinkedHashMap<>(values));
        }

        public ProtocolChoice with(Map<String, String> other) {
            return new ProtocolChoice(catalog, name, parameters, other);
        }

        /** Every parameter's default, by key. */
        public Map<String, String> defaults() {
            Map<String, String> m = new LinkedHashMap<>();
            parameters.forEach(p -> m.put(p.key(), p.defaultValue()));
            return m;
        }

        /** The value of every parameter (its default where none is given), in parameter order. */
        Map<String, String> file() {
            Map<String, String> m = new LinkedHashMap<>();
            parameters.forEach(p -> m.put(p.key(), values.getOrDefault(p.key(), p.defaultValue()).strip()));
            return m;
        }

        /** Writes {@link #file()} as a properties file. */
        void write(Path file, String comment) throws IOException {
            AtomicFiles.write(file, w -> {
                if (comment != null) {
                    w.write("# " + comment + "\n");
                }
                for (Map.Entry<String, String> e : file().entrySet()) {
                    w.write(e.getKey() + " = " + e.getValue() + "\n");
                }
            });
        }
    }

    /** A configuration that passed every check: what a run needs beside the protocol's values. */
    public record Checked(Scenario scenario, int drones, String backend, double speedup, double minAltitudeM,
                          long seed, LinkModel link, Path sitlBinary, VehicleOptions vehicles, int refreshMs,
                          int minRedrawPx, boolean protocolOn, ProtocolChoice protocol, List<String> protocols) {

        public Checked {
            protocols = List.copyOf(protocols);
        }

        /** The scenario's missions: the most drones that can fly. */
        public int maxDrones() {
            return scenario.droneCount();
        }

        /** The same with {@code n} drones (1..{@link #maxDrones()}). */
        public Checked withDrones(int n) {
            return new Checked(scenario, n, backend, speedup, minAltitudeM, seed, link, sitlBinary, vehicles,
                    refreshMs, minRedrawPx, protocolOn, protocol, protocols);
        }

        /**
         * The run: the chosen plug-in with these values, or none with the protocol off; the engine's collision
         * check from the same values, through the plug-in's and the engine's own loaders.
         */
        public RunSpec spec(ProtocolChoice chosen, Path configDir, Path outDir) throws IOException, InputException {
            Scenario flown = new Scenario(scenario.name(), scenario.folder(), scenario.missions().subList(0, drones),
                    scenario.speedsMps().subList(0, drones));
            ExperimentConfig config = ExperimentConfig.defaults(drones, speedup, minAltitudeM, seed);
            Path file = outDir.resolve(PROTOCOL_FILE);
            chosen.write(file, null);
            Protocol flownProtocol = protocolOn ? chosen.catalog().configure(chosen.name(), file)
                    : chosen.catalog().configure(NONE, null);
            MediumConfig medium = MediumConfig.load(file);
            Optional<String> close = CloseStarts.problem(flown, medium);
            if (close.isPresent()) {
                throw new InputException(flown.folder(), close.get() + "; move a start apart (the command line's "
                        + "--allow-close-starts flies it anyway)");
            }
            return new RunSpec(flown, backend, config, sitlBinary, configDir, outDir, flownProtocol,
                    medium, link, Experiment.CollisionPolicy.STOP, vehicles)
                    .withWarnings(chosen.catalog().warnings());
        }
    }

    public Checked check(DesktopSettings s) throws InputException {
        checkBackend(s.backend());
        double speedup = positive("--speedup", s.speedup());
        double minAltitudeM = positive("--min-altitude", s.minAltitudeM());
        long seed = whole("--seed", s.seed(), Long.MIN_VALUE, Long.MAX_VALUE);
        int refreshMs = (int) whole("refresh period (ms)", s.refreshMs(), 10, 10_000);
        int minRedrawPx = (int) whole("minimum redraw (px)", s.minRedrawPx(), 0, 1000);
        LinkModel link = LinkModels.parse(s.linkOption());
        Path sitl = SitlBackend.NAME.equals(s.backend()) ? SitlBinary.resolve(s.sitlBinary(), env) : null;
        VehicleOptions vehicles = vehicles(s);
        Scenario all = scenario(s, minAltitudeM);
        int drones = (int) whole("--drones", s.drones(), 1, all.droneCount());
        List<String> names = catalog.factories().stream().map(ProtocolFactory::name).filter(n -> !NONE.equals(n))
                .toList();
        // a plug-in remembered from a jar since removed: the thesis' (the drop-down offers the others)
        String name = names.contains(s.protocolName()) || names.isEmpty() ? s.protocolName()
                : names.contains(THESIS) ? THESIS : names.get(0);
        ProtocolChoice chosen = choice(catalog, name, s.protocol());
        return new Checked(all, drones, s.backend(), speedup, minAltitudeM, seed, link, sitl, vehicles, refreshMs,
                minRedrawPx, s.protocolOn(), protocolOrDefaults(chosen), names);
    }

    static String checkBackend(String backend) throws InputException {
        if (!List.of(EmulatedBackend.NAME, SitlBackend.NAME, VAGRANT).contains(backend)) {
            throw new InputException("--backend: unknown backend '" + backend + "' (emulated, sitl, vagrant)");
        }
        return backend;
    }

    /** How the configuration's vehicles are reached: the controller's address and port, the VMs. */
    static VehicleOptions vehicles(DesktopSettings s) throws InputException {
        return new VehicleOptions(VehicleOptions.controllerUdp(s.host().strip(),
                (int) whole("--port", s.port(), Integer.MIN_VALUE, Integer.MAX_VALUE)), vms(s), null);
    }

    /** The drone VMs of the vagrant backend (the command line's defaults beside the folder), else null. */
    private static VagrantOptions vms(DesktopSettings s) throws InputException {
        if (!VAGRANT.equals(s.backend())) {
            return null;
        }
        Path dir = s.vmFolder().isBlank() ? null : path(s.vmFolder());
        VagrantOptions.checkVmDir(dir);
        return new VagrantOptions(dir, "vagrant", VmCommand.DEFAULT_TEMPLATE, VagrantOptions.defaultKnownHosts(dir),
                VagrantTimeouts.defaults());
    }

    private static Path path(String text) throws InputException {
        try {
            return Path.of(text.strip());
        } catch (InvalidPathException e) {
            throw new InputException("not a valid path: " + e.getInput());
        }
    }

    /** The plug-ins, as `collisionsim protocols` lists them. */
    ProtocolCatalog catalog() {
        return catalog;
    }

    /** The built-in thesis protocol with {@code values} (what a battery flies against none). */
    static ProtocolChoice thesis(Map<String, String> values) {
        try {
            return choice(ProtocolCatalog.builtIn(), THESIS, values);
        } catch (InputException e) {
            throw new IllegalStateException("the program's own thesis protocol is missing", e);
        }
    }

    /** The plug-in named {@code name} with {@code values}; its parameters and the medium's keys it lacks. */
    static ProtocolChoice choice(ProtocolCatalog plugins, String name, Map<String, String> values)
            throws InputException {
        ProtocolFactory f = plugins.find(name);
        List<Parameter> parameters = new ArrayList<>(f.parameters());
        for (Parameter m : Parameters.MEDIUM) {
            if (parameters.stream().noneMatch(p -> p.key().equals(m.key()))) {
                parameters.add(m);
            }
        }
        return new ProtocolChoice(plugins, f.name(), parameters, values);
    }

    private Scenario scenario(DesktopSettings s, double minAltitudeM) throws InputException {
        try {
            if (s.missionFiles().isEmpty()) {
                if (s.scenarioFolder().isBlank()) {
                    throw new InputException("pick a scenario folder, or mission files and a speeds file");
                }
                return loader.load(Path.of(s.scenarioFolder().strip()), minAltitudeM, null);
            }
            if (s.speedsFile().isBlank()) {
                throw new InputException("pick the speeds file of the mission files");
            }
            List<Path> files = s.missionPaths();
            Path folder = files.get(0).toAbsolutePath().getParent();
            return loader.load(String.valueOf(folder.getFileName()), folder, files, Path.of(s.speedsFile().strip()),
                    minAltitudeM, null);
        } catch (InvalidPathException e) {
            throw new InputException("not a valid path: " + e.getInput());
        }
    }

    /**
     * The remembered protocol values, or the defaults when they do not pass: with the protocol on the protocol
     * dialog shows and checks them; with it off only the collision check uses them.
     */
    private ProtocolChoice protocolOrDefaults(ProtocolChoice chosen) {
        try {
            return chosen.with(protocol(chosen));
        } catch (InputException e) {
            return chosen.with(chosen.defaults());
        }
    }

    /**
     * The values of {@code chosen}, checked by the plug-in's own loader and the medium's (those of
     * {@code --protocol-config}) from a temporary copy, so the checks and messages are the file's own; the message
     * names the key, not the temporary file. Returns every parameter's value.
     */
    public Map<String, String> protocol(ProtocolChoice chosen) throws InputException {
        Path tmp = null;
        try {
            tmp = Files.createTempFile("collisionsim-protocol", ".properties");
            chosen.write(tmp, null);
            chosen.catalog().configure(chosen.name(), tmp);
            MediumConfig.load(tmp);
            return chosen.file();
        } catch (InputException e) {
            String prefix = e.file() + (e.line() > 0 ? ":" + e.line() : "") + ": ";
            String m = e.getMessage();
            throw new InputException(m.startsWith(prefix) ? m.substring(prefix.length()) : m);
        } catch (IOException e) {
            throw new InputException("cannot check the protocol's values: " + e.getMessage());
        } finally {
            if (tmp != null) {
                try {
                    Files.deleteIfExists(tmp);
                } catch (IOException e) {
                    // a leftover temporary file in the temp folder harms nothing
                }
            }
        }
    }

    /**
     * The values of a properties file for {@code chosen} (the protocol dialog's Load), checked by the plug-in's and
     * the medium's loaders; a bad line is named by file and line. Keys the file does not set get their defaults.
     */
    public Map<String, String> protocolFile(ProtocolChoice chosen, Path file) throws InputException {
        Map<String, String> values = new LinkedHashMap<>(chosen.defaults());
        values.putAll(chosen.catalog().configure(chosen.name(), file).parameters());
        values.putAll(MediumConfig.load(file).toProperties());
        values.keySet().retainAll(chosen.defaults().keySet());
        return values;
    }

    static double positive(String option, String text) throws InputException {
        double v;
        try {
            v = Double.parseDouble(text.strip());
        } catch (NumberFormatException e) {
            throw new InputException(option + ": not a number: '" + text + "'");
        }
        if (!(v > 0) || Double.isInfinite(v)) {
            throw new InputException(option + ": must be a positive number, got " + text.strip());
        }
        return v;
    }

    static long whole(String option, String text, long min, long max) throws InputException {
        long v;
        try {
            v = Long.parseLong(text.strip());
        } catch (NumberFormatException e) {
            throw new InputException(option + ": not a whole number: '" + text + "'");
        }
        if (v < min || v > max) {
            throw new InputException(option + ": must be in [" + min + ", " + max + "], got " + v);
        }
        return v;
    }
}
