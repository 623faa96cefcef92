package org.collisionsim.cli;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.UnknownHostException;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.InputException;
import org.collisionsim.vehicle.emulator.EmulatorHost;
import org.collisionsim.vehicle.emulator.EmulatorOptions;
import org.collisionsim.vehicle.emulator.HostedCopter;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code collisionsim emulate}: N emulated drones served where SITL would serve them (TCP 5760 + 10·n), so MAVProxy,
 * QGroundControl or a pymavlink script can fly them as they would fly SITL.
 */
@Command(name = "emulate", mixinStandardHelpOptions = true,
        description = "Serve N emulated ArduCopter drones on TCP 127.0.0.1:5760+10*n (n = 0..N-1, like SITL -I n) "
                + "until interrupted.")
final class EmulateCommand implements Callable<Integer> {

    @Option(names = "--drones", paramLabel = "N", defaultValue = "1", description = "How many (default 1).")
    int drones;

    @Option(names = "--home", paramLabel = "lat,lon,alt,yaw", required = true,
            description = "Start position of every drone, as SITL's --home.")
    String home;

    @Option(names = "--speedup", paramLabel = "S", defaultValue = "1",
            description = "Simulated seconds per wall second (default 1).")
    double speedup;

    @Option(names = "--out", paramLabel = "udp:HOST:PORT",
            description = "Also send each drone's MAVLink to this UDP address, as MAVProxy's --out does (e.g. "
                    + "udp:127.0.0.1:14550 for QGroundControl); drone n then has system id n.")
    String out;

    @Override
    public Integer call() throws Exception {
        OptionRanges.count("--drones", drones, 1, 255); // SITL instance ports: 5760 + 10 * (0..254)
        OptionRanges.positive("--speedup", speedup, OptionRanges.MAX_SPEEDUP);
        double[] h = parseHome(home);
        InetSocketAddress udpOut = out == null ? null : parseUdpOut(out);
        GeoPoint start = new GeoPoint(h[0], h[1], h[2]);
        CountDownLatch interrupted = new CountDownLatch(1);
        try (EmulatorHost host = new EmulatorHost(speedup, EmulatorOptions.arduCopter357(),
                w -> System.err.println("warning: " + w))) {
            List<HostedCopter> served = host.serveSitlPorts(Collections.nCopies(drones, start),
                    Collections.nCopies(drones, h[3]), udpOut);
            Runtime.getRuntime().addShutdownHook(new Thread(() -> {
                served.forEach(HostedCopter::close);
                interrupted.countDown();
            }, "emulate-shutdown"));
            for (int n = 1; n <= drones; n++) {
                System.out.println("drone " + n + ": MAVLink on tcp:" + EmulatorHost.sitlTcpAddress(n).getHostString()
                        + ":" + EmulatorHost.sitlTcpAddress(n).getPort() + (udpOut == null ? ""
                        : " and to " + out + " (system id " + n + ")"));
            }
            System.out.println("serving " + drones + " emulated drone(s) at " + start + ", speed-up " + speedup
                    + "; Ctrl-C to stop");
            interrupted.await();
        }
        return 0;
    }

    /** MAVProxy's {@code udp:HOST:PORT} (also {@code udpout:}), HOST an IP address. */
    static InetSocketAddress parseUdpOut(String text) throws InputException {
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("(?:udp|udpout):([0-9.]+):([0-9]{1,5})")
                .matcher(text);
        if (!m.matches() || Integer.parseInt(m.group(2)) < 1 || Integer.parseInt(m.group(2)) > 65535) {
            throw new InputException("--out: expected udp:HOST:PORT with an IPv4 address, got '" + text + "'");
        }
        try {
            return new InetSocketAddress(InetAddress.getByName(m.group(1)), Integer.parseInt(m.group(2)));
        } catch (UnknownHostException e) {
            throw new InputException("--out: not an IP address: '" + m.group(1) + "'");
        }
    }

    static double[] parseHome(String text) throws InputException {
        String[] parts = text.split(",");
        if (parts.length != 4) {
            throw new InputException("--home: expected lat,lon,alt,yaw, got '" + text + "'");
        }
        double[] v = new double[4];
        for (int i = 0; i < 4; i++) {
            try {
                v[i] = Double.parseDouble(parts[i].trim());
            } catch (NumberFormatException e) {
                throw new InputException("--home: '" + parts[i] + "' is not a number");
            }
            if (!Double.isFinite(v[i])) {
                throw new InputException("--home: '" + parts[i] + "' is not a finite number");
            }
        }
        if (Math.abs(v[0]) > 90 || Math.abs(v[1]) > 180) {
            throw new InputException("--home: latitude must be in [-90, 90] and longitude in [-180, 180]");
        }
        if (Math.abs(v[2]) > OptionRanges.MAX_ALTITUDE_M || Math.abs(v[3]) > 360) {
            throw new InputException("--home: altitude must be in [-10000, 10000] m and yaw in [-360, 360] degrees");
        }
        return v;
    }
}
