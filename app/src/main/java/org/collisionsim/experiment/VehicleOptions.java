package org.collisionsim.experiment;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.UnknownHostException;
import org.collisionsim.api.InputException;
import org.collisionsim.vehicle.vagrant.VagrantOptions;

/**
 * How the vehicles are reached, beyond the backend's name.
 *
 * @param controllerUdp where the controller's MAVLink UDP socket binds and UDP vehicles send (loopback unless a
 *                      host-only address is named; port 0: any free port)
 * @param vagrant       the drone VMs (vagrant backend only, else null)
 * @param mavproxy      the mavproxy.py executable between each SITL and the controller (sitl backend with
 *                      {@code --via mavproxy}), or null to talk to SITL directly
 */
public record VehicleOptions(InetSocketAddress controllerUdp, VagrantOptions vagrant, String mavproxy) {

    public static VehicleOptions defaults() {
        return new VehicleOptions(new InetSocketAddress("127.0.0.1", 0), null, null);
    }

    /**
     * The controller's UDP address of {@code --host-ip} and {@code --port} (the command line's and the desktop's):
     * a literal address only, as a name would be looked up in DNS, and a VM cannot send to a name anyway.
     */
    public static InetSocketAddress controllerUdp(String hostIp, int port) throws InputException {
        if (!hostIp.matches("[0-9.]+|[0-9a-fA-F:]*:[0-9a-fA-F:.]*")) {
            throw new InputException("--host-ip: expected an IP address, got '" + hostIp + "'");
        }
        if (port < 0 || port > 65535) {
            throw new InputException("--port: must be 0..65535, got " + port);
        }
        try {
            return new InetSocketAddress(InetAddress.getByName(hostIp), port);
        } catch (UnknownHostException e) {
            throw new InputException("--host-ip: not an IP address: '" + hostIp + "'");
        }
    }
}
