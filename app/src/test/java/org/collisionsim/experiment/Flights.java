package org.collisionsim.experiment;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.clock.ClockMode;
import org.collisionsim.link.Unrestricted;
import org.collisionsim.api.InputException;
import org.collisionsim.mission.Scenario;
import org.collisionsim.mission.ScenarioLoader;
import org.collisionsim.vehicle.emulator.EmulatedBackend;

/** Whole runs of the thesis scenarios on the built-in emulator, fast and on ephemeral ports. */
final class Flights {

    static final Path THESIS = Path.of("missions", "thesis");
    /**
     * Fast enough for the suite. The emulator's physics and the protocol's timers are simulated time, so a thread
     * starved for T of wall time loses speedup·T of reactions: at 30 on a loaded 2-core machine (load 8) setups
     * and take-offs timed out; at 20 a flight beside two other simulators once passed closer than planned; 15,
     * one flight at a time, leaves a margin.
     */
    static final double SPEEDUP = 15;
    /** Whole flights run one at a time (with the CLI's): each keeps a core busy at this speed-up. */
    static final String ONE_FLIGHT_AT_A_TIME = "collisionsim-emulated-flights";
    static final long SEED = 7;

    private Flights() {
    }

    static Scenario scenario(String name) throws InputException {
        return load(THESIS.resolve(name));
    }

    static Scenario load(Path folder) throws InputException {
        return new ScenarioLoader().load(folder, 5, null);
    }

    /**
     * The SPEC §8 defaults but for two: the Broker on any free port, so runs can share the machine; and the
     * collision check every 0.1 s, because at the default 0.5 s two head-on drones (closing at 20 m/s) are within
     * 5 m for about one period only, and a sampled check can miss their collision.
     */
    static Path protocolConfig(Path tempDir) throws IOException {
        Path file = tempDir.resolve("protocol.properties");
        Files.writeString(file, "collision.checkPeriodMs = 100\n");
        return file;
    }

    /** The thesis protocol when {@code protocolOn}, else none; on virtual time. */
    static RunSpec spec(Scenario scenario, Path tempDir, Path outDir, boolean protocolOn,
                        Experiment.CollisionPolicy policy) throws IOException, InputException {
        return spec(scenario, tempDir, outDir, protocolOn ? "thesis" : "none", policy);
    }

    static RunSpec spec(Scenario scenario, Path tempDir, Path outDir, String protocol,
                        Experiment.CollisionPolicy policy) throws IOException, InputException {
        Path config = protocolConfig(tempDir);
        return new RunSpec(scenario, EmulatedBackend.NAME,
                ExperimentConfig.defaults(scenario.droneCount(), SPEEDUP, 5, SEED).withClock(ClockMode.VIRTUAL), null,
                Path.of("config"), outDir,
                ProtocolCatalog.builtIn().find(protocol).configure(config), MediumConfig.load(config),
                new Unrestricted(), policy);
    }

    /** The same run on the wall-clock-scaled clock at {@link #SPEEDUP}: for what only wall time has. */
    static RunSpec scaled(RunSpec spec) {
        return new RunSpec(spec.scenario(), spec.backend(), spec.experiment().withClock(ClockMode.SCALED),
                spec.sitlBinary(), spec.configDir(), spec.outDir(), spec.protocol(), spec.medium(), spec.link(),
                spec.collisions(), spec.vehicles());
    }

    /** Keeps every line a run reports, to explain a failed assertion. */
    static class Log implements ExperimentListener {
        private final List<String> lines = Collections.synchronizedList(new ArrayList<>());

        @Override
        public void phase(Phase phase, double simS) {
            lines.add(String.format("[%.1f] phase %s", simS, phase));
        }

        @Override
        public void waypointReached(int droneId, int seq, double simS) {
            lines.add(String.format("[%.1f] drone %d waypoint %d", simS, droneId, seq));
        }

        @Override
        public void event(String text, double simS) {
            lines.add(String.format("[%.1f] %s", simS, text));
        }

        @Override
        public String toString() {
            synchronized (lines) {
                return String.join("\n", lines);
            }
        }
    }
}
