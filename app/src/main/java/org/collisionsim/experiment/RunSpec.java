package org.collisionsim.experiment;

import java.nio.file.Path;
import java.util.List;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.link.LinkModel;
import org.collisionsim.mission.Scenario;
import org.collisionsim.api.Protocol;

/**
 * Everything one run needs: the scenario and how to fly it.
 *
 * @param backend      "emulated", "sitl" or "vagrant"
 * @param sitlBinary   the arducopter binary (sitl only, else null)
 * @param configDir    where config/ lives (the SITL defaults file)
 * @param outDir       where the results (and SITL logs) go
 * @param protocol     the protocol plug-in, configured ("none" for runs without one)
 * @param medium       how collisions are judged
 * @param vehicles     the controller's UDP address, the drone VMs, MAVProxy
 * @param warnings     what was wrong before the run that it survives (a broken plug-in jar skipped), one line
 *                     each: the run's warnings begin with them
 */
public record RunSpec(Scenario scenario, String backend, ExperimentConfig experiment, Path sitlBinary,
                      Path configDir, Path outDir, Protocol protocol, MediumConfig medium, LinkModel link,
                      Experiment.CollisionPolicy collisions, VehicleOptions vehicles, List<String> warnings) {

    public RunSpec {
        warnings = List.copyOf(warnings);
    }

    /** Without warnings. */
    public RunSpec(Scenario scenario, String backend, ExperimentConfig experiment, Path sitlBinary, Path configDir,
                   Path outDir, Protocol protocol, MediumConfig medium, LinkModel link,
                   Experiment.CollisionPolicy collisions, VehicleOptions vehicles) {
        this(scenario, backend, experiment, sitlBinary, configDir, outDir, protocol, medium, link, collisions,
                vehicles, List.of());
    }

    /** With the default {@link VehicleOptions}: loopback, SITL reached directly. */
    public RunSpec(Scenario scenario, String backend, ExperimentConfig experiment, Path sitlBinary, Path configDir,
                   Path outDir, Protocol protocol, MediumConfig medium, LinkModel link,
                   Experiment.CollisionPolicy collisions) {
        this(scenario, backend, experiment, sitlBinary, configDir, outDir, protocol, medium, link, collisions,
                VehicleOptions.defaults());
    }

    public RunSpec withProtocol(Protocol other, Experiment.CollisionPolicy policy, Path newOutDir) {
        return new RunSpec(scenario, backend, experiment, sitlBinary, configDir, newOutDir, other, medium, link,
                policy, vehicles, warnings);
    }

    public RunSpec withVehicles(VehicleOptions options) {
        return new RunSpec(scenario, backend, experiment, sitlBinary, configDir, outDir, protocol, medium, link,
                collisions, options, warnings);
    }

    public RunSpec withWarnings(List<String> lines) {
        return new RunSpec(scenario, backend, experiment, sitlBinary, configDir, outDir, protocol, medium, link,
                collisions, vehicles, lines);
    }
}
