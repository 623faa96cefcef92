package org.collisionsim.experiment;

import java.nio.file.Path;
import org.collisionsim.avoidance.ProtocolConfig;
import org.collisionsim.link.LinkModel;
import org.collisionsim.mission.Scenario;

/**
 * Everything one run needs: the scenario and how to fly it.
 *
 * @param backend      "emulated" or "sitl"
 * @param sitlBinary   the arducopter binary (sitl only, else null)
 * @param configDir    where config/ lives (the SITL defaults file)
 * @param outDir       where the results (and SITL logs) go
 * @param protocolOn   whether the avoidance protocol runs
 */
public record RunSpec(Scenario scenario, String backend, ExperimentConfig experiment, Path sitlBinary,
                      Path configDir, Path outDir, boolean protocolOn, ProtocolConfig protocol, LinkModel link,
                      Experiment.CollisionPolicy collisions) {

    public RunSpec withProtocol(boolean on, Experiment.CollisionPolicy policy, Path newOutDir) {
        return new RunSpec(scenario, backend, experiment, sitlBinary, configDir, newOutDir, on, protocol, link, policy);
    }
}
