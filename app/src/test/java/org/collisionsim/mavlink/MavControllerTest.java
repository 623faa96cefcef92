package org.collisionsim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.ParamSet;
import io.dronefleet.mavlink.common.SetMode;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import org.collisionsim.clock.EventLoop;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mission.MissionItem;
import org.collisionsim.vehicle.MavEndpoint;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/** The controller over real loopback UDP and TCP sockets against {@link ScriptedPeer}s. */
class MavControllerTest {

    private static final List<MissionItem> MISSION = List.of(
            MissionItem.waypoint(new GeoPoint(39.48002291664762, -0.349832986208919, 0)),
            MissionItem.waypoint(new GeoPoint(39.4801, -0.3450, 20)),
            MissionItem.waypoint(new GeoPoint(39.47987251755895, -0.3323858446839183, 20)),
            MissionItem.landHere());

    // 10x: a 1.5 s simulated timeout is 150 ms of wall time
    private final EventLoop loop = EventLoop.paced(10);
    private final List<String> warnings = new java.util.ArrayList<>();
    private final MavController controller = new MavController(loop,
            new MavControllerConfig(new InetSocketAddress("127.0.0.1", 0), Duration.ofMillis(1500), 3, 10,
                    Duration.ofSeconds(10)), warnings::add);
    private final List<ScriptedPeer> peers = new java.util.ArrayList<>();

    @AfterEach
    void tearDown() {
        controller.close();
        loop.close();
        peers.forEach(ScriptedPeer::close);
    }

    private ScriptedPeer peer() {
        ScriptedPeer p = new ScriptedPeer();
        peers.add(p);
        return p;
    }

    /** Runs the controller's loop (its sockets polled inside) until the condition holds, within a deadline. */
    private void await(String what, BooleanSupplier condition) {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(10);
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("timed out waiting for " + what);
            }
            loop.idle();
        }
    }

    private <T> T result(CompletableFuture<T> f) throws Exception {
        await("the order's end", f::isDone);
        return f.get();
    }

    private void start() throws java.io.IOException {
        controller.openSockets();
        controller.start();
    }

    @Test
    void fliesTheWholeSequenceOverUdpWithAnOldFirmware() throws Exception {
        start();
        ScriptedPeer peer = peer();
        peer.armRefusals = 2;
        peer.loseItemOnce.add(2);
        InetSocketAddress peerAddress = peer.startUdp(controller.udpAddress());
        Drone drone = controller.attach(1, new MavEndpoint.Udp(peerAddress));
        List<String> texts = new java.util.concurrent.CopyOnWriteArrayList<>();
        drone.telemetry().addListener(new DroneListener() {
            @Override
            public void onStatusText(int severity, String text) {
                texts.add(text);
            }
        });

        await("position", () -> drone.telemetry().online() && drone.state().hasPosition() && drone.state().gpsReady());
        assertThat(drone.state().position().latDeg()).isCloseTo(39.4800229, org.assertj.core.data.Offset.offset(1e-6));
        assertThat(drone.state().velocityNorthMps()).isEqualTo(1.0);
        assertThat(drone.state().headingDeg()).isEqualTo(90.0);

        assertThat(result(drone.mission().setup(MISSION, 500_000_000f))).isEqualTo(CommandResult.OK);
        assertThat(peer.mission).hasSize(4);
        assertThat(peer.receivedOf(ParamSet.class).get(0).paramId()).isEqualTo("BATT_CAPACITY");
        assertThat(peer.receivedOf(io.dronefleet.mavlink.common.MissionItem.class)
                .stream().filter(i -> i.seq() == 2)).hasSizeGreaterThanOrEqualTo(2); // lost once, sent again

        assertThat(result(drone.action().takeOffSequence(20))).isEqualTo(CommandResult.OK);
        assertThat(peer.armed).isTrue();
        assertThat(texts).contains("PreArm: Waiting for Nav Checks");
        assertThat(peer.receivedOf(SetMode.class)).isNotEmpty(); // DO_SET_MODE was unsupported
        await("armed GUIDED in the snapshot", () -> drone.state().armed() && drone.state().mode() == CopterMode.GUIDED);

        assertThat(result(drone.action().startMission(10, 1))).isEqualTo(CommandResult.OK);
        assertThat(drone.state().mode()).isEqualTo(CopterMode.AUTO);

        assertThat(result(drone.action().stop())).isEqualTo(CommandResult.OK);
        assertThat(drone.state().mode()).isEqualTo(CopterMode.LOITER);
        await("throttle override repeated", () -> peer.throttleOverrides.get() >= 3);
        assertThat(peer.receivedOf(io.dronefleet.mavlink.minimal.Heartbeat.class)).isNotEmpty(); // ground station
        assertThat(result(drone.action().releaseControl())).isEqualTo(CommandResult.OK);

        MavStats stats = controller.stats();
        assertThat(stats.received()).isPositive();
        assertThat(stats.sent()).isPositive();
        // dropped may count heartbeats the peer sent before it was attached: they came from an unknown source
    }

    @Test
    void tellsApartDronesOfUnknownSendersOnOneHostByTheirSystemId() throws Exception {
        start();
        ScriptedPeer two = peer();
        two.systemId = 2;
        ScriptedPeer three = peer();
        three.systemId = 3;
        three.v2 = true;
        two.startUdp(controller.udpAddress());
        three.startUdp(controller.udpAddress());
        Drone droneTwo = controller.attach(2, new MavEndpoint.Udp(MavEndpoint.Udp.ANY_SENDER));
        Drone droneThree = controller.attach(3, new MavEndpoint.Udp(MavEndpoint.Udp.ANY_SENDER));

        await("both online", () -> droneTwo.telemetry().online() && droneThree.telemetry().online());
        assertThat(result(droneThree.mission().setup(MISSION, 500_000_000f))).isEqualTo(CommandResult.OK);

        assertThat(three.mission).hasSize(4);
        assertThat(two.mission).isEmpty(); // the answers went back to the sender of system 3 only
    }

    @Test
    void connectsOverTcpToAVehicleThatListensLateAndSpeaksTheNewMissionProtocol() throws Exception {
        // A port free now, on an address no other test binds (a test binding 127.0.0.1:0 in parallel could be
        // given the same port number, but on another address).
        InetAddress lateHost = InetAddress.getByName("127.0.0.3");
        int port;
        try (ServerSocket probe = new ServerSocket(0, 1, lateHost)) {
            port = probe.getLocalPort();
        }
        start();
        Drone drone = controller.attach(1, new MavEndpoint.Tcp(new InetSocketAddress(lateHost, port)));
        ScriptedPeer peer = peer();
        peer.v2 = true;
        peer.requestInt = true;
        peer.doSetModeSupported = true;
        peer.ignoreCounts = 1;
        peer.loseItemOnce.add(1);
        peer.loseItemOnce.add(3);
        peer.startTcp(new InetSocketAddress(lateHost, port)); // after the controller began trying

        await("online", drone.telemetry()::online);
        assertThat(result(drone.mission().upload(MISSION))).isEqualTo(CommandResult.OK);
        assertThat(peer.receivedOf(MissionCount.class)).hasSizeGreaterThanOrEqualTo(2); // the first was ignored
        assertThat(peer.receivedOf(MissionItemInt.class)).hasSizeGreaterThanOrEqualTo(6);
        assertThat(peer.receivedOf(io.dronefleet.mavlink.common.MissionItem.class)).isEmpty();

        MissionDownload read = result(drone.mission().download());
        assertThat(read.result()).isEqualTo(CommandResult.OK);
        assertThat(read.items()).hasSize(4);
        for (int seq = 0; seq < 4; seq++) {
            assertThat(MissionMessages.sameItem(MISSION.get(seq), read.items().get(seq))).isTrue();
        }

        assertThat(result(drone.action().setMode(CopterMode.GUIDED))).isEqualTo(CommandResult.OK);
        assertThat(peer.receivedOf(SetMode.class)).isEmpty(); // DO_SET_MODE was enough
        assertThat(result(drone.action().moveTo(new GeoPoint(39.4801, -0.3460, 20)))).isEqualTo(CommandResult.OK);
        assertThat(result(drone.action().takeOff(5))).isEqualTo(CommandResult.DENIED); // not armed
    }

    @Test
    void tellsUdpDronesApartBySourceAddressAlthoughBothAreSystemOne() throws Exception {
        start();
        ScriptedPeer a = peer();
        ScriptedPeer b = peer();
        Drone droneA = controller.attach(1, new MavEndpoint.Udp(a.startUdp(controller.udpAddress())));
        Drone droneB = controller.attach(2, new MavEndpoint.Udp(b.startUdp(controller.udpAddress())));
        await("both online", () -> droneA.telemetry().online() && droneB.telemetry().online());

        CompletableFuture<CommandResult> fa = droneA.action().setParam("WPNAV_SPEED", 1000);
        CompletableFuture<CommandResult> fb = droneB.action().setParam("WPNAV_SPEED", 500);
        assertThat(result(fa)).isEqualTo(CommandResult.OK);
        assertThat(result(fb)).isEqualTo(CommandResult.OK);
        assertThat(a.receivedOf(ParamSet.class)).extracting(ParamSet::paramValue).containsOnly(1000f);
        assertThat(b.receivedOf(ParamSet.class)).extracting(ParamSet::paramValue).containsOnly(500f);
        assertThat(controller.drones()).containsExactly(droneA, droneB);

        try (java.net.DatagramSocket stranger = new java.net.DatagramSocket(0, InetAddress.getLoopbackAddress())) {
            byte[] junk = {(byte) 0xFE, 0, 0, 0, 0, 0, 0, 0};
            stranger.send(new java.net.DatagramPacket(junk, junk.length, controller.udpAddress()));
        }
        await("unroutable datagram counted", () -> controller.stats().dropped() >= 1);
    }

    @Test
    void ordersFailWithLinkLostWhenTheControllerCloses() throws Exception {
        start();
        Drone drone = controller.attach(1, new MavEndpoint.Udp(new InetSocketAddress("127.0.0.1", 9))); // nobody
        CompletableFuture<CommandResult> f = drone.action().arm();
        controller.close();
        assertThat(result(f)).isEqualTo(CommandResult.LINK_LOST);
    }

    @Test
    void detachClosesTheConnectionFromThisSideAndFailsPendingOrders() throws Exception {
        // 127.0.0.2: apart from the late-listening test's address and from the other tests' 127.0.0.1
        InetAddress loopback2 = InetAddress.getByName("127.0.0.2");
        try (ServerSocket vehicle = new ServerSocket(0, 1, loopback2)) {
            start();
            Drone drone = controller.attach(1, new MavEndpoint.Tcp(
                    new InetSocketAddress(loopback2, vehicle.getLocalPort())));
            try (java.net.Socket accepted = vehicle.accept()) {
                CompletableFuture<CommandResult> pending = drone.action().arm(); // never answered
                controller.detach(drone);
                assertThat(result(pending)).isEqualTo(CommandResult.LINK_LOST);
                accepted.setSoTimeout(10_000);
                java.io.InputStream in = accepted.getInputStream();
                while (in.read() >= 0) {
                    // whatever the controller sent before it let go; the end of stream is what counts
                }
                assertThat(controller.drones()).doesNotContain(drone);
            }
        }
    }
}
