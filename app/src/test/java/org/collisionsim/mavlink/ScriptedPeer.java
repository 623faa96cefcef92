package org.collisionsim.mavlink;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.ardupilotmega.EkfStatusReport;
import io.dronefleet.mavlink.common.CommandAck;
import io.dronefleet.mavlink.common.CommandLong;
import io.dronefleet.mavlink.common.GlobalPositionInt;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavMissionResult;
import io.dronefleet.mavlink.common.MavResult;
import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.MissionAck;
import io.dronefleet.mavlink.common.MissionClearAll;
import io.dronefleet.mavlink.common.MissionCount;
import io.dronefleet.mavlink.common.MissionCurrent;
import io.dronefleet.mavlink.common.MissionItemInt;
import io.dronefleet.mavlink.common.MissionRequest;
import io.dronefleet.mavlink.common.MissionRequestInt;
import io.dronefleet.mavlink.common.MissionRequestList;
import io.dronefleet.mavlink.common.MissionSetCurrent;
import io.dronefleet.mavlink.common.ParamSet;
import io.dronefleet.mavlink.common.ParamValue;
import io.dronefleet.mavlink.common.RcChannelsOverride;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.common.SetMode;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.minimal.Heartbeat;
import io.dronefleet.mavlink.minimal.MavAutopilot;
import io.dronefleet.mavlink.minimal.MavState;
import io.dronefleet.mavlink.minimal.MavType;
import io.dronefleet.mavlink.util.EnumValue;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicInteger;
import org.collisionsim.mission.MissionItem;

/**
 * A minimal scripted ArduCopter over a real loopback socket, written with dronefleet directly: heartbeats every
 * 100 ms, telemetry once streams are requested, the command and mission subset the controller uses. Knobs
 * choose the firmware generation (MAVLink 2, MISSION_REQUEST_INT, DO_SET_MODE support) and faults (refused
 * arming, lost mission items). Its own threads are test scaffolding, not code under test.
 */
final class ScriptedPeer implements AutoCloseable {

    // knobs, set before start()
    boolean v2;
    boolean requestInt;
    boolean doSetModeSupported;
    int armRefusals;
    /** Items whose first copy the peer loses: it asks again after its own timeout. */
    final Set<Integer> loseItemOnce = Collections.synchronizedSet(new HashSet<>());
    /** MISSION_COUNTs the peer ignores. */
    int ignoreCounts;
    /** The MAVLink system id it sends with (SITL's default, 1, unless SYSID_THISMAV says otherwise). */
    int systemId = 1;

    // observed
    final List<Object> received = new CopyOnWriteArrayList<>();
    final AtomicInteger throttleOverrides = new AtomicInteger();
    volatile List<MissionItem> mission = List.of();
    volatile boolean streaming;
    volatile int mode = CopterMode.STABILIZE.customMode();
    volatile boolean armed;

    private final ByteArrayOutputStream encoded = new ByteArrayOutputStream();
    private final MavlinkConnection encoder = MavlinkConnection.create(new ByteArrayInputStream(new byte[0]), encoded);
    private final List<Thread> threads = new ArrayList<>();
    private volatile boolean running = true;

    // mission transfer state (reader thread)
    private MissionItem[] incoming;
    private int expectedSeq = -1;
    private long requestWallNanos;

    // transport
    private DatagramSocket udp;
    private InetSocketAddress controller;
    private ServerSocket server;
    private volatile OutputStream tcpOut;

    /** UDP: sends to the controller from its own ephemeral port. */
    InetSocketAddress startUdp(InetSocketAddress controllerAddress) throws IOException {
        udp = new DatagramSocket(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0));
        controller = controllerAddress;
        spawn("peer-udp-rx", this::receiveUdp);
        spawn("peer-tx", this::transmitLoop);
        return (InetSocketAddress) udp.getLocalSocketAddress();
    }

    /** TCP: listens on the given port (0: any) like SITL's 5760 + 10·n. */
    InetSocketAddress startTcp(int port) throws IOException {
        return startTcp(new InetSocketAddress(InetAddress.getLoopbackAddress(), port));
    }

    InetSocketAddress startTcp(InetSocketAddress address) throws IOException {
        server = new ServerSocket(address.getPort(), 1, address.getAddress());
        spawn("peer-tcp", this::serveTcp);
        return (InetSocketAddress) server.getLocalSocketAddress();
    }

    private void spawn(String name, Runnable r) {
        Thread t = new Thread(r, name);
        t.setDaemon(true);
        threads.add(t);
        t.start();
    }

    private void receiveUdp() {
        byte[] buf = new byte[2048];
        while (running) {
            try {
                DatagramPacket p = new DatagramPacket(buf, buf.length);
                udp.receive(p);
                MavlinkConnection c = MavlinkConnection.create(
                        new ByteArrayInputStream(buf, 0, p.getLength()), OutputStream.nullOutputStream());
                while (true) {
                    handle(c.next());
                }
            } catch (EOFException endOfDatagram) {
                // next datagram
            } catch (IOException e) {
                return;
            }
        }
    }

    private void serveTcp() {
        try (Socket s = server.accept()) {
            tcpOut = s.getOutputStream();
            spawn("peer-tx", this::transmitLoop);
            InputStream in = s.getInputStream();
            MavlinkConnection c = MavlinkConnection.create(in, OutputStream.nullOutputStream());
            while (running) {
                handle(c.next());
            }
        } catch (IOException e) {
            // closed
        }
    }

    private void transmitLoop() {
        long next = System.nanoTime();
        while (running) {
            long now = System.nanoTime();
            if (now - next >= 0) {
                next = now + 100_000_000L;
                send(Heartbeat.builder().type(MavType.MAV_TYPE_QUADROTOR)
                        .autopilot(MavAutopilot.MAV_AUTOPILOT_ARDUPILOTMEGA)
                        .baseMode(EnumValue.create(armed ? 128 | 1 : 1)).customMode(mode)
                        .systemStatus(MavState.MAV_STATE_STANDBY).mavlinkVersion(3).build());
                if (streaming) {
                    send(GlobalPositionInt.builder().lat(394800229).lon(-3498329).alt(20000).relativeAlt(armed ? 5000 : 0)
                            .vx(100).vy(-50).vz(0).hdg(9000).build());
                    send(EkfStatusReport.builder().flags(EnumValue.create(895)).build());
                }
                synchronized (this) {
                    if (expectedSeq >= 0 && now - requestWallNanos > 100_000_000L) {
                        requestItem(); // the item never came: ask again, as ArduPilot does
                    }
                }
            }
            java.util.concurrent.locks.LockSupport.parkNanos(5_000_000L); // the peer's own pace, not a wait
        }
    }

    private synchronized void handle(MavlinkMessage<?> m) {
        Object p = m.getPayload();
        received.add(p);
        if (p instanceof RequestDataStream) {
            streaming = true;
        } else if (p instanceof SetMode sm) {
            mode = (int) sm.customMode();
            ack(11, MavResult.MAV_RESULT_ACCEPTED);
        } else if (p instanceof CommandLong c) {
            command(c);
        } else if (p instanceof ParamSet ps) {
            send(ParamValue.builder().paramId(ps.paramId()).paramValue(ps.paramValue()).paramCount(1).build());
        } else if (p instanceof MissionSetCurrent sc) {
            send(MissionCurrent.builder().seq(sc.seq()).build());
        } else if (p instanceof MissionClearAll) {
            mission = List.of();
            send(MissionAck.builder().type(MavMissionResult.MAV_MISSION_ACCEPTED).build());
        } else if (p instanceof MissionCount c) {
            if (ignoreCounts > 0) {
                ignoreCounts--;
                return;
            }
            incoming = new MissionItem[c.count()];
            expectedSeq = 0;
            requestItem();
        } else if (p instanceof io.dronefleet.mavlink.common.MissionItem gi && gi.current() == 2) {
            send(MissionAck.builder().type(MavMissionResult.MAV_MISSION_ACCEPTED).build()); // guided go-to
        } else if (MissionMessages.seqOf(p) >= 0 && expectedSeq >= 0) {
            missionItem(p);
        } else if (p instanceof MissionRequestList) {
            send(MissionCount.builder().count(mission.size()).build());
        } else if (p instanceof MissionRequest r) {
            send(MissionMessages.toItem(mission.get(r.seq()), r.seq(), 0, FAKE_LINK));
        } else if (p instanceof MissionRequestInt r) {
            send(MissionMessages.toItemInt(mission.get(r.seq()), r.seq(), 0, FAKE_LINK));
        } else if (p instanceof RcChannelsOverride rc && rc.chan3Raw() == 1500) {
            throttleOverrides.incrementAndGet();
        }
    }

    private void missionItem(Object p) {
        int seq = MissionMessages.seqOf(p);
        boolean rightType = requestInt == p instanceof MissionItemInt;
        if (seq != expectedSeq || !rightType || loseItemOnce.remove(seq)) {
            return;
        }
        incoming[seq] = MissionMessages.fromMessage(p);
        expectedSeq++;
        if (expectedSeq < incoming.length) {
            requestItem();
        } else {
            expectedSeq = -1;
            mission = List.of(incoming);
            send(MissionAck.builder().type(MavMissionResult.MAV_MISSION_ACCEPTED).build());
        }
    }

    private void requestItem() {
        requestWallNanos = System.nanoTime();
        send(requestInt ? MissionRequestInt.builder().seq(expectedSeq).build()
                : MissionRequest.builder().seq(expectedSeq).build());
    }

    private void command(CommandLong c) {
        int cmd = c.command().value();
        switch (cmd) {
            case 176 -> {
                if (doSetModeSupported) {
                    mode = (int) c.param2();
                    ack(cmd, MavResult.MAV_RESULT_ACCEPTED);
                } else {
                    ack(cmd, MavResult.MAV_RESULT_UNSUPPORTED);
                }
            }
            case 400 -> {
                if (armRefusals > 0) {
                    armRefusals--;
                    send(Statustext.builder().severity(MavSeverity.MAV_SEVERITY_CRITICAL)
                            .text("PreArm: Waiting for Nav Checks").build());
                    ack(cmd, MavResult.MAV_RESULT_TEMPORARILY_REJECTED);
                } else {
                    armed = c.param1() == 1;
                    ack(cmd, MavResult.MAV_RESULT_ACCEPTED);
                }
            }
            case 22 -> ack(cmd, armed && mode == CopterMode.GUIDED.customMode()
                    ? MavResult.MAV_RESULT_ACCEPTED : MavResult.MAV_RESULT_DENIED);
            default -> ack(cmd, MavResult.MAV_RESULT_ACCEPTED);
        }
    }

    private void ack(int command, MavResult result) {
        send(CommandAck.builder().command(EnumValue.<MavCmd>create(command)).result(result).build());
    }

    private synchronized void send(Object payload) {
        try {
            encoded.reset();
            if (v2) {
                encoder.send2(systemId, 1, payload);
            } else {
                encoder.send1(systemId, 1, payload);
            }
            byte[] bytes = encoded.toByteArray();
            if (udp != null) {
                udp.send(new DatagramPacket(bytes, bytes.length, controller));
            } else if (tcpOut != null) {
                tcpOut.write(bytes);
                tcpOut.flush();
            }
        } catch (IOException e) {
            // the controller is gone
        }
    }

    <T> List<T> receivedOf(Class<T> type) {
        return received.stream().filter(type::isInstance).map(type::cast).toList();
    }

    @Override
    public void close() {
        running = false;
        try {
            if (udp != null) {
                udp.close();
            }
            if (server != null) {
                server.close();
            }
            if (tcpOut != null) {
                tcpOut.close();
            }
        } catch (IOException ignored) {
            // closing
        }
    }

    private static final DroneLink FAKE_LINK = new FakeLink(new org.collisionsim.clock.ManualClock());
}
