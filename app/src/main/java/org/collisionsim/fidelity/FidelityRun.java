package org.collisionsim.fidelity;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Duration;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.clock.ClockMode;
import org.collisionsim.experiment.Experiment;
import org.collisionsim.experiment.ExperimentConfig;
import org.collisionsim.experiment.ExperimentListener;
import org.collisionsim.experiment.ProtocolCatalog;
import org.collisionsim.experiment.RunSpec;
import org.collisionsim.experiment.Runner;
import org.collisionsim.link.Unrestricted;
import org.collisionsim.api.InputException;
import org.collisionsim.mission.Scenario;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.Wind;

/**
 * How the fidelity tool flies a scenario: without a protocol, so nothing but the autopilot shapes the flight; every
 * drone started at once; a collision recorded, not acted on (without avoidance 2–4 collide, and landing everyone
 * there would cut the phases short); the SPEC's 5 m minimum altitude and seed 1, as {@code run}'s defaults.
 *
 * @param backend    "emulated" or "sitl"
 * @param clock      virtual for the emulator, scaled for SITL
 * @param speedup    on the scaled clock, simulated seconds per wall second
 * @param sitlBinary the arducopter binary (sitl only, else null)
 * @param configDir  config/ (the SITL defaults file both sides share)
 * @param wind       the same wind on both sides (SITL: SIM_WIND_*), or {@link Wind#CALM}
 */
public record FidelityRun(String backend, ClockMode clock, double speedup, Path sitlBinary, Path configDir,
                          Wind wind) {

    static final double MIN_ALTITUDE_M = 5;
    static final long SEED = 1;

    public RunResult fly(Scenario scenario, Path outDir, ExperimentListener listener)
            throws InputException, IOException {
        ExperimentConfig config = ExperimentConfig.defaults(scenario.droneCount(), speedup, MIN_ALTITUDE_M, SEED)
                .withClock(clock).withDisturbances(Duration.ZERO, wind);
        RunSpec spec = new RunSpec(scenario, backend, config, sitlBinary, configDir, outDir,
                ProtocolCatalog.builtIn().configure("none", null), MediumConfig.defaults(), new Unrestricted(),
                Experiment.CollisionPolicy.RECORD);
        return new Runner().run(spec, listener);
    }
}
