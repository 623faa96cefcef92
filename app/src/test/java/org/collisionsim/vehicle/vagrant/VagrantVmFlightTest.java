package org.collisionsim.vehicle.vagrant;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetSocketAddress;
import java.nio.file.Path;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.experiment.Experiment;
import org.collisionsim.experiment.ExperimentConfig;
import org.collisionsim.experiment.ProtocolCatalog;
import org.collisionsim.experiment.ExperimentListener;
import org.collisionsim.experiment.Phase;
import org.collisionsim.experiment.RunSpec;
import org.collisionsim.experiment.Runner;
import org.collisionsim.experiment.VehicleOptions;
import org.collisionsim.link.LinkModels;
import org.collisionsim.mission.ScenarioLoader;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;
import org.collisionsim.report.SummaryText;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Scenario 1 in two real VMs (tag "vm", excluded from the default run): COLLISIONSIM_VM_DIR names a fleet made
 * by vagrant/make-fleet with a working provider; COLLISIONSIM_VM_SPEEDUP (default 1; 0.1 under QEMU without
 * acceleration) and COLLISIONSIM_HOST_IP (default 192.168.56.1) as for the command line. Minutes per VM.
 */
@Tag("vm")
class VagrantVmFlightTest {

    @TempDir
    Path out;

    @Test
    void fliesTheFirstScenarioInTwoRealVms() throws Exception {
        String fleet = System.getenv("COLLISIONSIM_VM_DIR");
        Assumptions.assumeTrue(fleet != null, "set COLLISIONSIM_VM_DIR to a fleet of two drone VMs");
        double speedup = Double.parseDouble(System.getenv().getOrDefault("COLLISIONSIM_VM_SPEEDUP", "1"));
        String hostIp = System.getenv().getOrDefault("COLLISIONSIM_HOST_IP", "192.168.56.1");
        VagrantOptions vms = new VagrantOptions(Path.of(fleet), "vagrant", VmCommand.DEFAULT_TEMPLATE,
                VagrantOptions.defaultKnownHosts(Path.of(fleet)), VagrantTimeouts.defaults());
        RunSpec spec = new RunSpec(new ScenarioLoader().load(Path.of("missions/thesis/1-perpendicular"), 5, null),
                VagrantBackend.NAME, ExperimentConfig.defaults(2, speedup, 5, 1), null, Path.of("config"), out,
                ProtocolCatalog.builtIn().find("none").configure(null), MediumConfig.defaults(), LinkModels.parse("unrestricted"), Experiment.CollisionPolicy.RECORD)
                .withVehicles(new VehicleOptions(new InetSocketAddress(hostIp, 0), vms, null));

        RunResult result = new Runner().run(spec, new ExperimentListener() {
            @Override
            public void phase(Phase phase, double simS) {
                System.out.printf("[%8.1f s] phase %s%n", simS, phase);
            }

            @Override
            public void waypointReached(int droneId, int seq, double simS) {
                System.out.printf("[%8.1f s] drone %d: waypoint %d%n", simS, droneId, seq);
            }

            @Override
            public void event(String text, double simS) {
                System.out.printf("[%8.1f s] %s%n", simS, text);
            }
        });

        System.out.print(SummaryText.format(result)); // the figures docs/vagrant.md gives
        assertThat(result.outcome()).as("abort reason: %s", result.abortReason()).isEqualTo("completed");
        for (DroneResult d : result.drones()) {
            assertThat(d.landed()).as("drone %d landed", d.id()).isTrue();
        }
    }
}
