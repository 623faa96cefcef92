package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.minimal.Heartbeat;
import java.io.IOException;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.SocketTimeoutException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mavlink.MavCodec;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code emulate --out udp:HOST:PORT}: every served drone also sends its MAVLink to one UDP address, with its own
 * system id, and answers there, as MAVProxy's --out does; read by a plain UDP socket and by pymavlink.
 */
class EmulatorUdpOutTest {

    private static final GeoPoint HOME = new GeoPoint(39.48, -0.35, 0);
    private static final long DEADLINE_NANOS = TimeUnit.SECONDS.toNanos(10);

    @TempDir
    Path tmp;

    @Test
    void twoDronesSendToOneUdpAddressWithTheirOwnSystemIdsAndAnswerThere() throws Exception {
        try (DatagramSocket gcs = new DatagramSocket(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0));
             EmulatorHost host = new EmulatorHost(1, EmulatorOptions.arduCopter357(), w -> { })) {
            gcs.setSoTimeout(100);
            InetSocketAddress out = (InetSocketAddress) gcs.getLocalSocketAddress();
            InetSocketAddress anyPort = new InetSocketAddress(InetAddress.getLoopbackAddress(), 0);
            host.serveTcp(1, HOME, 0, anyPort, out);
            host.serveTcp(2, HOME, 90, anyPort, out);
            MavCodec codec = new MavCodec(255, 190, MavCodec.Version.V2);

            Set<Integer> heard = new HashSet<>();
            InetSocketAddress drone2 = null;
            long deadline = System.nanoTime() + DEADLINE_NANOS;
            while (heard.size() < 2 && System.nanoTime() < deadline) {
                DatagramPacket p = receive(gcs);
                for (MavlinkMessage<?> m : p == null ? List.<MavlinkMessage<?>>of() : codec.decode(p.getData(), 0,
                        p.getLength())) {
                    if (m.getPayload() instanceof Heartbeat) {
                        heard.add(m.getOriginSystemId());
                        if (m.getOriginSystemId() == 2) {
                            drone2 = (InetSocketAddress) p.getSocketAddress();
                        }
                    }
                }
            }
            assertThat(heard).containsExactlyInAnyOrder(1, 2);

            // the reply path: drone 2 streams its position once asked from the --out address
            byte[] ask = codec.encode(RequestDataStream.builder().targetSystem(2).targetComponent(1).reqStreamId(0)
                    .reqMessageRate(10).startStop(1).build());
            gcs.send(new DatagramPacket(ask, ask.length, drone2));
            boolean position = false;
            deadline = System.nanoTime() + DEADLINE_NANOS;
            while (!position && System.nanoTime() < deadline) {
                DatagramPacket p = receive(gcs);
                if (p != null) {
                    position = codec.decode(p.getData(), 0, p.getLength()).stream().anyMatch(m ->
                            m.getOriginSystemId() == 2 && m.getPayload() instanceof GlobalPositionInt);
                }
            }
            assertThat(position).as("GLOBAL_POSITION_INT from system 2").isTrue();
        }
    }

    @Test
    void pymavlinkSeesBothDronesOnItsUdpPort() throws Exception {
        Assumptions.assumeTrue(pythonHas("pymavlink"), "pymavlink is not installed (pip install MAVProxy)");
        Path script = tmp.resolve("listen.py");
        Files.writeString(script, """
                import sys
                from pymavlink import mavutil
                m = mavutil.mavlink_connection('udpin:127.0.0.1:0')
                print(m.port.getsockname()[1], flush=True)
                seen = set()
                while len(seen) < 2:
                    msg = m.recv_match(type='HEARTBEAT', blocking=True, timeout=10)
                    if msg is None:
                        sys.exit('no heartbeat from both drones')
                    seen.add(msg.get_srcSystem())
                print('systems', *sorted(seen), flush=True)
                """);
        Process python = new ProcessBuilder("python3", script.toString()).redirectErrorStream(true).start();
        try (EmulatorHost host = new EmulatorHost(1, EmulatorOptions.arduCopter357(), w -> { })) {
            var lines = python.inputReader(StandardCharsets.UTF_8);
            int port = Integer.parseInt(lines.readLine().strip());
            InetSocketAddress out = new InetSocketAddress(InetAddress.getLoopbackAddress(), port);
            InetSocketAddress anyPort = new InetSocketAddress(InetAddress.getLoopbackAddress(), 0);
            host.serveTcp(1, HOME, 0, anyPort, out);
            host.serveTcp(2, HOME, 0, anyPort, out);
            assertThat(python.waitFor(20, TimeUnit.SECONDS)).as("pymavlink finished").isTrue();
            assertThat(lines.readLine()).isEqualTo("systems 1 2");
            assertThat(python.exitValue()).isZero();
        } finally {
            python.destroyForcibly();
        }
    }

    private static DatagramPacket receive(DatagramSocket socket) throws IOException {
        DatagramPacket p = new DatagramPacket(new byte[2048], 2048);
        try {
            socket.receive(p);
            return p;
        } catch (SocketTimeoutException e) {
            return null;
        }
    }

    private static boolean pythonHas(String module) throws InterruptedException {
        try {
            Process p = new ProcessBuilder("python3", "-c", "import " + module).start();
            return p.waitFor(20, TimeUnit.SECONDS) && p.exitValue() == 0;
        } catch (IOException e) {
            return false;
        }
    }
}
