package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.ParamValue;
import io.dronefleet.mavlink.common.ParamRequestRead;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.util.Arrays;
import java.util.function.Predicate;
import org.junit.jupiter.api.Test;

/** The host over real loopback sockets, with a tiny dronefleet client on the test side. */
class EmulatorHostTest {

    private static final long DEADLINE_MS = 5000;

    private static RequestDataStream allStreams() {
        return RequestDataStream.builder().targetSystem(1).targetComponent(1).reqStreamId(0).reqMessageRate(10)
                .startStop(1).build();
    }

    /** Polls datagrams until one decodes to a matching message, within the deadline. */
    private static MavlinkMessage<?> awaitUdp(DatagramSocket socket, Predicate<Object> match) throws IOException {
        long end = System.currentTimeMillis() + DEADLINE_MS;
        byte[] buf = new byte[2048];
        MavlinkConnection decoder = null;
        while (System.currentTimeMillis() < end) {
            DatagramPacket p = new DatagramPacket(buf, buf.length);
            try {
                socket.receive(p);
            } catch (SocketTimeoutException e) {
                continue;
            }
            decoder = MavlinkConnection.create(new ByteArrayInputStream(Arrays.copyOf(buf, p.getLength())),
                    OutputStream.nullOutputStream());
            MavlinkMessage<?> m = decoder.next();
            if (match.test(m.getPayload())) {
                return m;
            }
        }
        throw new AssertionError("no matching message within " + DEADLINE_MS + " ms");
    }

    private static void sendUdp(DatagramSocket socket, InetSocketAddress to, Object payload, boolean v1)
            throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        MavlinkConnection c = MavlinkConnection.create(InputStream.nullInputStream(), out);
        if (v1) {
            c.send1(255, 190, payload);
        } else {
            c.send2(255, 190, payload);
        }
        socket.send(new DatagramPacket(out.toByteArray(), out.size(), to));
    }

    @Test
    void udpCopterSendsHeartbeatsThenPositionsOnRequest() throws Exception {
        try (DatagramSocket gcs = new DatagramSocket(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0));
             EmulatorHost host = new EmulatorHost(1, EmulatorOptions.arduCopter357(), w -> { })) {
            gcs.setSoTimeout(200);
            HostedCopter v = host.addUdp(CopterHarness.HOME, 0, (InetSocketAddress) gcs.getLocalSocketAddress());
            InetSocketAddress drone = v.localAddress();

            MavlinkMessage<?> hb = awaitUdp(gcs, p -> p instanceof Heartbeat);
            assertThat(hb.getOriginSystemId()).isEqualTo(1);
            assertThat(((Heartbeat) hb.getPayload()).autopilot().entry())
                    .isEqualTo(MavAutopilot.MAV_AUTOPILOT_ARDUPILOTMEGA);

            sendUdp(gcs, drone, allStreams(), false);
            GlobalPositionInt pos = (GlobalPositionInt) awaitUdp(gcs, p -> p instanceof GlobalPositionInt)
                    .getPayload();
            assertThat(pos.lat() / 1e7).isCloseTo(CopterHarness.HOME.latDeg(), org.assertj.core.api.Assertions.within(1e-6));
            assertThat(v.died()).isNotDone();
        }
    }

    @Test
    void udpCopterAnswersMavlink1PeersInMavlink1AndCountsBadFrames() throws Exception {
        try (DatagramSocket gcs = new DatagramSocket(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0));
             EmulatorHost host = new EmulatorHost(1, EmulatorOptions.arduCopter357(), w -> { })) {
            gcs.setSoTimeout(200);
            HostedCopter c = host.addUdp(CopterHarness.HOME, 0, (InetSocketAddress) gcs.getLocalSocketAddress());
            byte[] garbage = {(byte) 0xFE, 3, 0, 1, 1, 0, 1, 2, 3, 9, 9};
            gcs.send(new DatagramPacket(garbage, garbage.length, c.localAddress()));
            sendUdp(gcs, c.localAddress(), ParamRequestRead.builder().targetSystem(1).targetComponent(1)
                    .paramId("WPNAV_SPEED").paramIndex(-1).build(), true);
            MavlinkMessage<?> answer = awaitUdp(gcs, p -> p instanceof ParamValue);
            assertThat(answer).isNotInstanceOf(io.dronefleet.mavlink.Mavlink2Message.class);
            assertThat(((ParamValue) answer.getPayload()).paramValue()).isEqualTo(500f);
            assertThat(c.badFrames()).isEqualTo(1);
            assertThat(host.copterCount()).isEqualTo(1);
            c.close();
            assertThat(host.copterCount()).isZero();
            assertThat(c.died()).isNotDone();
        }
    }

    @Test
    void tcpCopterServesOneClientAtATimeAndAcceptsTheNextAfterDisconnect() throws Exception {
        try (EmulatorHost host = new EmulatorHost(1, EmulatorOptions.arduCopter357(), w -> { })) {
            HostedCopter c = host.serveTcp(1, CopterHarness.HOME, 0,
                    new InetSocketAddress(InetAddress.getLoopbackAddress(), 0));
            for (int round = 0; round < 2; round++) {
                try (Socket s = new Socket(c.localAddress().getAddress(), c.localAddress().getPort())) {
                    s.setSoTimeout((int) DEADLINE_MS);
                    MavlinkConnection client = MavlinkConnection.create(s.getInputStream(), s.getOutputStream());
                    assertThat(awaitStream(client, p -> p instanceof Heartbeat)).isNotNull();
                    client.send2(255, 190, allStreams());
                    assertThat(awaitStream(client, p -> p instanceof GlobalPositionInt)).isNotNull();
                }
            }
        }
    }

    private static Object awaitStream(MavlinkConnection client, Predicate<Object> match) throws IOException {
        long end = System.currentTimeMillis() + DEADLINE_MS;
        while (System.currentTimeMillis() < end) {
            MavlinkMessage<?> m = client.next();
            if (match.test(m.getPayload())) {
                return m.getPayload();
            }
        }
        throw new AssertionError("no matching message within " + DEADLINE_MS + " ms");
    }

    @Test
    void sitlPortNumbering() {
        assertThat(EmulatorHost.sitlTcpAddress(1).getPort()).isEqualTo(5760);
        assertThat(EmulatorHost.sitlTcpAddress(3).getPort()).isEqualTo(5780);
    }
}
