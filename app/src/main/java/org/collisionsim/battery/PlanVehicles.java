package org.collisionsim.battery;

import java.nio.file.Path;
import java.time.Duration;
import org.collisionsim.experiment.VehicleOptions;
import org.collisionsim.api.InputException;
import org.collisionsim.vehicle.vagrant.VagrantOptions;
import org.collisionsim.vehicle.vagrant.VagrantTimeouts;

/**
 * How a battery's runs reach their vehicles, as plan.json keeps it ({@link VehicleOptions} in plain values): the
 * controller's UDP address, MAVProxy between SITL and the controller, the fleet of drone VMs.
 *
 * @param hostIp       {@code --host-ip}
 * @param port         {@code --port} (0: any free port, so runs at once do not collide)
 * @param mavproxy     {@code --via mavproxy}'s executable, or null
 * @param vmDir        the fleet, absolute (vagrant backend only, else null, like the four after it)
 * @param vagrant      the vagrant executable
 * @param vmCommand    the command template run in each VM
 * @param knownHosts   the VMs' known-hosts file, absolute
 * @param vmUpTimeoutS the longest {@code vagrant up}
 */
public record PlanVehicles(String hostIp, int port, String mavproxy, String vmDir, String vagrant, String vmCommand,
                           String knownHosts, double vmUpTimeoutS) {

    public static PlanVehicles of(VehicleOptions v) {
        VagrantOptions vms = v.vagrant();
        return new PlanVehicles(v.controllerUdp().getAddress().getHostAddress(), v.controllerUdp().getPort(),
                v.mavproxy(), vms == null ? null : absolute(vms.vmDir()), vms == null ? null : vms.vagrant(),
                vms == null ? null : vms.vmCommand(), vms == null ? null : absolute(vms.knownHosts()),
                vms == null ? 0 : vms.timeouts().up().toMillis() / 1000.0);
    }

    private static String absolute(Path p) {
        return p.toAbsolutePath().normalize().toString();
    }

    /** Back to what a run is given. */
    public VehicleOptions options() throws InputException {
        VagrantOptions vms = vmDir == null ? null : new VagrantOptions(Path.of(vmDir), vagrant, vmCommand,
                Path.of(knownHosts), VagrantTimeouts.defaults().withUp(Duration.ofMillis(Math.round(vmUpTimeoutS * 1000))));
        return new VehicleOptions(VehicleOptions.controllerUdp(hostIp, port), vms, mavproxy);
    }

}
