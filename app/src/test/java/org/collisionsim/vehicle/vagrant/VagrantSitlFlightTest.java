package org.collisionsim.vehicle.vagrant;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.collisionsim.api.Protocol;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.experiment.Experiment;
import org.collisionsim.experiment.ExperimentConfig;
import org.collisionsim.experiment.ProtocolCatalog;
import org.collisionsim.experiment.ExperimentListener;
import org.collisionsim.experiment.OrdersProbe;
import org.collisionsim.experiment.RunSpec;
import org.collisionsim.experiment.Runner;
import org.collisionsim.experiment.VehicleOptions;
import org.collisionsim.link.LinkModels;
import org.collisionsim.mission.ScenarioLoader;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.sitl.RealSitl;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The vagrant path with what a VM made from vagrant/ runs: the default VM command over SSH starts
 * vagrant/collisionsim-drone as sim_vehicle.py, which runs the real arducopter and a real MAVProxy forwarding
 * by UDP; skipped without ARDUCOPTER_BIN or mavproxy.py.
 */
@Tag("sitl")
class VagrantSitlFlightTest {

    @TempDir
    Path tmp;

    @Test
    void fliesTheFirstScenarioWithSitlAndMavproxyStartedOverSsh() throws Exception {
        try (FakeVm vm = twoSitlVms()) {
            RunResult result = new Runner().run(spec(vm, ProtocolCatalog.builtIn().find("none").configure(null)),
                    ExperimentListener.SILENT);

            assertThat(result.outcome()).as("abort reason: %s", result.abortReason()).isEqualTo("completed");
            for (DroneResult d : result.drones()) {
                assertThat(d.landed()).as("drone %d landed", d.id()).isTrue();
                assertThat(d.flightTimeS()).as("drone %d flight time", d.id()).isBetween(140.0, 220.0);
            }
            assertThat(Files.readString(tmp.resolve("out/vm-2.log"))).contains("system id 2")
                    .contains("online system 2");
        }
    }

    /** The 3-D and precise orders through the same path (MAVProxy between): the probe and bounds of SITL's test. */
    @Test
    void theOrdersProbeFliesThroughTheVmPathAsOnSitl() throws Exception {
        try (FakeVm vm = twoSitlVms()) {
            StringBuilder log = new StringBuilder();
            RunResult result = new Runner().run(spec(vm, OrdersProbe.configured()), new ExperimentListener() {
                @Override
                public void phase(org.collisionsim.experiment.Phase phase, double simS) {
                    event("phase: " + phase, simS);
                }

                @Override
                public void waypointReached(int droneId, int seq, double simS) {
                    event("drone " + droneId + " reached " + seq, simS);
                }

                @Override
                public void event(String text, double simS) {
                    log.append(simS).append(' ').append(text).append('\n');
                }
            });
            OrdersProbe.assertMeasured(result, log);
        }
    }

    /** Two stopped VMs whose command runs the real SITL and MAVProxy; skipped without them. */
    private FakeVm twoSitlVms() throws Exception {
        RealSitl.binaryOrSkip();
        RealSitl.mavproxyOrSkip();
        FakeVm vm = new FakeVm(tmp);
        vm.behaviour = FakeVm.Behaviour.SITL;
        vm.folder(1, "shutoff");
        vm.folder(2, "shutoff");
        return vm;
    }

    private RunSpec spec(FakeVm vm, Protocol protocol) throws Exception {
        VagrantOptions vms = new VagrantOptions(vm.fleet(), vm.vagrant.toString(), VmCommand.DEFAULT_TEMPLATE,
                tmp.resolve("known_hosts"), VagrantTimeouts.defaults().withUp(Duration.ofSeconds(30)));
        return new RunSpec(new ScenarioLoader().load(Path.of("missions/thesis/1-perpendicular"), 5, null),
                VagrantBackend.NAME, ExperimentConfig.defaults(2, 3, 5, 1), null, Path.of("config"),
                tmp.resolve("out"), protocol, MediumConfig.defaults(), LinkModels.parse("unrestricted"),
                Experiment.CollisionPolicy.RECORD)
                .withVehicles(new VehicleOptions(new InetSocketAddress("127.0.0.1", 0), vms, null));
    }
}
