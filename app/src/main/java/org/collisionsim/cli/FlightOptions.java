package org.collisionsim.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.time.Duration;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.clock.ClockMode;
import org.collisionsim.experiment.CloseStarts;
import org.collisionsim.experiment.PluginSources;
import org.collisionsim.experiment.ProtocolCatalog;
import org.collisionsim.link.LinkModel;
import org.collisionsim.link.LinkModels;
import org.collisionsim.mission.Scenario;
import org.collisionsim.api.InputException;
import org.collisionsim.api.Protocol;
import org.collisionsim.vehicle.LinkFaults;
import org.collisionsim.vehicle.Wind;
import org.collisionsim.vehicle.emulator.EmulatedBackend;
import org.collisionsim.vehicle.sitl.SitlBackend;
import org.collisionsim.vehicle.sitl.SitlBinary;
import org.collisionsim.experiment.VehicleOptions;
import org.collisionsim.vehicle.vagrant.VagrantBackend;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** The options shared by {@code run} and {@code battery}: how the drones are flown. */
final class FlightOptions {

    @Option(names = "--backend", paramLabel = "emulated|sitl|vagrant", defaultValue = "emulated",
            description = "Vehicles: the built-in emulator (default), ArduCopter SITL processes or Vagrant VMs.")
    String backend;

    @Mixin
    VehicleCliOptions vehicleOptions;

    @Option(names = "--speedup", paramLabel = "S",
            description = "Simulated seconds per wall second (default 10 on the emulator, 1 on SITL).")
    Double speedup;

    @Option(names = "--clock", paramLabel = "virtual|scaled",
            description = "How time passes: virtual (the default on the emulator: as fast as the CPU allows, the "
                    + "same results for the same seed on any machine) or scaled (wall time × --speedup: to watch, and "
                    + "the only one for SITL and VMs). --speedup alone means scaled.")
    String clock;

    @Option(names = "--min-altitude", paramLabel = "M", defaultValue = "5",
            description = "Minimum flight altitude in metres (default ${DEFAULT-VALUE}).")
    double minAltitudeM;

    @Option(names = "--seed", paramLabel = "N", defaultValue = "1",
            description = "Seed of every random choice (link losses, start delays, gusts), so a run repeats; a "
                    + "battery's first seed (default ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--sitl-bin", paramLabel = "PATH",
            description = "The arducopter SITL binary (default: $ARDUCOPTER_BIN).")
    String sitlBin;

    @Option(names = "--link", paramLabel = "unrestricted|fixed:R|80211a|csma[:logdistance]|ns3[:FILE]",
            defaultValue = "80211a",
            description = "Wireless link model between drones (default ${DEFAULT-VALUE}); csma and ns3 model the "
                    + "shared channel (contention, collisions), on every clock: docs/link.md.")
    String link;

    @Option(names = "--protocol-config", paramLabel = "FILE",
            description = "The protocol's parameters, and the engine's collision keys (default: every default; "
                    + "config/protocol.properties lists the thesis protocol's).")
    Path protocolConfig;

    @Option(names = "--protocol", paramLabel = "NAME", defaultValue = "thesis",
            description = "The protocol plug-in (default ${DEFAULT-VALUE}; on = thesis, off = none; "
                    + "'collisionsim protocols' lists them).")
    String protocol;

    @Option(names = "--protocol-jar", paramLabel = "FILE",
            description = "A jar of protocol plug-ins (repeatable); the jars of protocols/ are always loaded (a "
                    + "broken one there is skipped with a warning).")
    List<Path> protocolJars = new ArrayList<>();

    /** Loaded once: every question about the plug-ins is asked of the same jars, a skipped one said once. */
    private ProtocolCatalog catalog;


    @Option(names = "--allow-close-starts",
            description = "Fly a scenario whose drones start closer than the collision distance (they collide at "
                    + "once), with a warning, rather than refuse it.")
    boolean allowCloseStarts;

    @Option(names = "--start-jitter", paramLabel = "S", defaultValue = "0",
            description = "Each drone starts its mission after a random (seeded) delay of up to S simulated seconds "
                    + "(default ${DEFAULT-VALUE}: all at once).")
    double startJitterS;

    @Option(names = "--wind", paramLabel = "SPEED,DIR[,TURB]",
            description = "Wind in m/s, from DIR degrees (clockwise from north), gusts of TURB m/s; on the emulator "
                    + "and on SITL (SIM_WIND_SPD/DIR/TURB). Default: calm.")
    String wind;

    @Option(names = "--mavlink-fault", paramLabel = "loss=P,dup=P,reorder=P,delay=MS[,jitter=MS][,after=S]",
            description = "Faults on every drone's MAVLink link, both ways, seeded (virtual time only): frames lost, "
                    + "duplicated, held back so that later ones overtake them, delayed; after=S starts them S simulated seconds into the run. Default: none.")
    String mavlinkFault;

    /** Metres: far beyond any GPS, still a number the emulator's frame handles. */
    private static final double MAX_GPS_NOISE_M = 100;

    @Option(names = "--gps-noise", paramLabel = "M", defaultValue = "0",
            description = "Standard deviation, metres, of the emulator's reported positions on each horizontal axis "
                    + "(a slowly wandering GPS error, seeded; default ${DEFAULT-VALUE}: exact).")
    double gpsNoiseM;

    /**
     * Refuses a scenario whose drones start within the collision distance (one line naming the folder, the drones
     * and the distance), or with {@code --allow-close-starts} warns of it on {@code err}.
     */
    void checkStarts(Scenario scenario, MediumConfig medium, PrintWriter err) throws InputException {
        Optional<String> problem = CloseStarts.problem(scenario, medium);
        if (problem.isEmpty()) {
            return;
        }
        if (!allowCloseStarts) {
            throw new InputException(scenario.folder(), problem.get() + "; move a start apart, or fly it anyway with "
                    + "--allow-close-starts");
        }
        err.println("warning: " + scenario.folder() + ": " + problem.get() + "; flown anyway (--allow-close-starts)");
    }

    double gpsNoiseM() throws InputException {
        return OptionRanges.nonNegative("--gps-noise", gpsNoiseM, MAX_GPS_NOISE_M);
    }

    LinkFaults mavlinkFaults() throws InputException {
        return mavlinkFault == null ? LinkFaults.NONE : LinkFaults.parse("--mavlink-fault", mavlinkFault);
    }

    double speedup() throws InputException {
        return OptionRanges.positive("--speedup", speedup != null ? speedup : EmulatedBackend.NAME.equals(backend) ? 10 : 1,
                OptionRanges.MAX_SPEEDUP);
    }

    ClockMode clock() throws InputException {
        return clock(clock, speedup != null, EmulatedBackend.NAME.equals(backend) ? null : backend);
    }

    /**
     * The clock {@code --clock} names; without it virtual time unless a speed-up was given. {@code otherBackend}:
     * the backend when it is not the emulator (it keeps its own time), else null.
     */
    static ClockMode clock(String option, boolean speedupGiven, String otherBackend) throws InputException {
        if (option == null) {
            return otherBackend == null && !speedupGiven ? ClockMode.VIRTUAL : ClockMode.SCALED;
        }
        return switch (option) {
            case "virtual" -> {
                if (otherBackend != null) {
                    throw new InputException("--clock virtual: only the built-in emulator runs on virtual time; "
                            + "--backend " + otherBackend + " keeps its own (use --clock scaled)");
                }
                if (speedupGiven) {
                    throw new InputException("--speedup: virtual time has no pace to set (--clock virtual); "
                            + "give one of the two");
                }
                yield ClockMode.VIRTUAL;
            }
            case "scaled" -> ClockMode.SCALED;
            default -> throw new InputException("--clock: expected virtual or scaled, got '" + option + "'");
        };
    }

    /** How the run's time passes, in words, for the one line a command prints before it flies. */
    String pace() throws InputException {
        return pace(clock(), speedup());
    }

    static String pace(ClockMode clock, double speedup) {
        return clock == ClockMode.VIRTUAL ? "virtual time" : "speed-up " + speedup;
    }

    double minAltitudeM() throws InputException {
        return OptionRanges.positive("--min-altitude", minAltitudeM, OptionRanges.MAX_ALTITUDE_M);
    }

    Duration startJitter() throws InputException {
        if (!(startJitterS >= 0) || startJitterS > 3600) {
            throw new InputException("--start-jitter: must be 0..3600 seconds, got " + startJitterS);
        }
        return Duration.ofMillis(Math.round(startJitterS * 1000));
    }

    Wind wind() throws InputException {
        return wind == null ? Wind.CALM : Wind.parse("--wind", wind);
    }

    Path sitlBinary() throws InputException {
        return SitlBackend.NAME.equals(backend) ? SitlBinary.resolve(sitlBin, System.getenv()) : null;
    }

    VehicleOptions vehicles() throws InputException {
        return vehicleOptions.vehicles(backend);
    }

    /** The chosen protocol, configured by --protocol-config. */
    Protocol protocol() throws InputException {
        return catalog().configure(protocol, protocolConfig);
    }

    /** How collisions are judged (the protocol file's collision keys). */
    MediumConfig medium() throws InputException {
        return MediumConfig.load(protocolConfig);
    }

    /** The name --protocol picks, its aliases resolved. */
    String protocolName() throws InputException {
        return catalog().find(protocol).name();
    }

    /** The program's plug-ins, those of --protocol-jar and those of protocols/ beside the program. */
    ProtocolCatalog catalog() throws InputException {
        if (catalog == null) {
            catalog = ProtocolCatalog.load(plugins(protocolJars));
        }
        return catalog;
    }

    /** The jars of protocols/ beside the program, and {@code jars}. */
    static PluginSources plugins(List<Path> jars) {
        return new PluginSources(home().resolve("protocols"), jars);
    }

    /** Says each skipped jar on standard error, in one line. */
    static void warn(List<String> warnings, PrintWriter err) {
        warnings.forEach(w -> err.println("collisionsim: warning: " + w));
        err.flush();
    }

    LinkModel linkModel() throws InputException {
        return LinkModels.parse(link);
    }

    void checkBackend() throws InputException {
        if (!Set.of(EmulatedBackend.NAME, SitlBackend.NAME, VagrantBackend.NAME).contains(backend)) {
            throw new InputException("--backend: unknown backend '" + backend + "' (emulated, sitl, vagrant)");
        }
    }

    /** config/ of the installation: the launcher passes its folder as collisionsim.home. */
    static Path configDir() {
        return home().resolve("config");
    }

    /** The installation's folder: the launcher passes it as collisionsim.home. */
    static Path home() {
        return Path.of(System.getProperty("collisionsim.home", "."));
    }

    /** The folder of a run's results: the option, else results/&lt;scenario&gt;-&lt;timestamp&gt;/. */
    static Path outDir(Path option, String scenario) {
        if (option != null) {
            return option;
        }
        String stamp = LocalDateTime.now().format(DateTimeFormatter
                .ofPattern("yyyyMMdd-HHmmss"));
        return Path.of("results", scenario + "-" + stamp);
    }
}
