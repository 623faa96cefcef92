package org.collisionsim.cli;

import java.nio.file.Path;
import java.time.Duration;
import org.collisionsim.experiment.VehicleOptions;
import org.collisionsim.api.InputException;
import org.collisionsim.vehicle.sitl.SitlBackend;
import org.collisionsim.vehicle.vagrant.VagrantBackend;
import org.collisionsim.vehicle.vagrant.VagrantOptions;
import org.collisionsim.vehicle.vagrant.VagrantTimeouts;
import org.collisionsim.vehicle.vagrant.VmCommand;
import picocli.CommandLine.Option;

/** The options of {@code run} and {@code battery} that say how the vehicles are reached: VMs, MAVProxy, addresses. */
final class VehicleCliOptions {

    @Option(names = "--vm-dir", paramLabel = "DIR",
            description = "vagrant backend: the folder of drone VMs 1..N (vagrant/make-fleet makes it).")
    Path vmDir;

    @Option(names = "--host-ip", paramLabel = "IP", defaultValue = "127.0.0.1",
            description = "The address the controller receives MAVLink on by UDP, e.g. the host-only 192.168.56.1 "
                    + "(default ${DEFAULT-VALUE}).")
    String hostIp;

    @Option(names = "--port", paramLabel = "P", defaultValue = "0",
            description = "The controller's UDP port, one for all drones (default 0: any free port).")
    int port;

    @Option(names = "--vm-command", paramLabel = "TEMPLATE", defaultValue = VmCommand.DEFAULT_TEMPLATE,
            description = "vagrant backend: what runs in each VM; placeholders {id} {lat} {lon} {alt} {heading} "
                    + "{host} {port} {speedup} (default: ${DEFAULT-VALUE}).")
    String vmCommand;

    @Option(names = "--vagrant-bin", paramLabel = "PATH", defaultValue = "vagrant",
            description = "vagrant backend: the vagrant executable (default ${DEFAULT-VALUE}, on the PATH).")
    String vagrantBin;

    @Option(names = "--known-hosts", paramLabel = "FILE",
            description = "vagrant backend: SSH known hosts of the VMs (default DIR/known_hosts of --vm-dir).")
    Path knownHosts;

    @Option(names = "--vm-up-timeout", paramLabel = "S", defaultValue = "900",
            description = "vagrant backend: seconds one vagrant up may take (default ${DEFAULT-VALUE}).")
    double vmUpTimeoutS;

    @Option(names = "--via", paramLabel = "direct|mavproxy", defaultValue = "direct",
            description = "sitl backend: talk to each SITL directly over TCP (default) or through a MAVProxy over UDP.")
    String via;

    @Option(names = "--mavproxy-bin", paramLabel = "PATH", defaultValue = "mavproxy.py",
            description = "With --via mavproxy: the MAVProxy executable (default ${DEFAULT-VALUE}, on the PATH).")
    String mavproxyBin;

    VehicleOptions vehicles(String backend) throws InputException {
        boolean vagrant = VagrantBackend.NAME.equals(backend);
        if (vmDir != null && !vagrant) {
            throw new InputException("--vm-dir: only with --backend vagrant");
        }
        if (vagrant) {
            VagrantOptions.checkVmDir(vmDir);
        }
        String mavproxy = switch (via) {
            case "direct" -> null;
            case "mavproxy" -> {
                if (!SitlBackend.NAME.equals(backend)) {
                    throw new InputException("--via mavproxy: only with --backend sitl (a VM runs its own)");
                }
                yield mavproxyBin;
            }
            default -> throw new InputException("--via: expected direct or mavproxy, got '" + via + "'");
        };
        VagrantOptions vms = !vagrant ? null : new VagrantOptions(vmDir, vagrantBin, vmCommand,
                knownHosts != null ? knownHosts : VagrantOptions.defaultKnownHosts(vmDir),
                VagrantTimeouts.defaults().withUp(Duration.ofMillis(
                        Math.round(1000 * OptionRanges.positive("--vm-up-timeout", vmUpTimeoutS,
                        OptionRanges.MAX_DURATION_S)))));
        return new VehicleOptions(VehicleOptions.controllerUdp(hostIp, port), vms, mavproxy);
    }
}
