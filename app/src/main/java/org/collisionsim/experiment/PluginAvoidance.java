package org.collisionsim.experiment;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.collisionsim.avoidance.BeaconExchange;
import org.collisionsim.clock.SimScheduler;
import org.collisionsim.geo.Utm;
import org.collisionsim.mavlink.Drone;
import org.collisionsim.mission.MissionItem;
import org.collisionsim.api.DroneProtocol;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.Protocol;
import org.collisionsim.api.ProtocolView;
import org.collisionsim.report.BeaconStats;

/**
 * A protocol plug-in in a run: one {@link DroneProtocol} per drone, made once every drone has a GPS fix, each with
 * its radio on the medium it is given (none when the protocol uses no radio), its timers and orders, its callbacks
 * run on the run's event loop. A plug-in that throws on a drone is reported once and stops on that drone only (which
 * goes back on its mission if the protocol had taken it out), and its figures so far are kept; one that loops or
 * blocks is caught by the {@link CallbackWatchdog} and voids the run ({@link #fatal()}). A drone the protocol never
 * started on reports nothing.
 */
public final class PluginAvoidance implements Avoidance {

    private final Protocol protocol;
    private final RadioMedium medium;
    private final SimScheduler scheduler;
    private final Utm utm;
    private final Map<Integer, List<MissionItem>> uploads;
    private final PluginRun run;
    private final ExperimentListener listener;
    private final CallbackWatchdog watchdog;
    /** Where each drone's protocol lives (its node's {@code protocol}); empty until {@link #start}. */
    private Fleet fleet = new Fleet();
    private boolean closed;

    /**
     * @param medium  where the radios meet (the in-memory medium), or null when the protocol uses no radio
     * @param uploads the mission each drone flies, as uploaded (seq 0 home), by drone id
     * @param run     what every drone's protocol may know of the run
     * @param watchdog watches the plug-in's callbacks; its owner closes it
     */
    PluginAvoidance(Protocol protocol, RadioMedium medium, SimScheduler scheduler, Utm utm,
                    Map<Integer, List<MissionItem>> uploads, PluginRun run, ExperimentListener listener,
                    CallbackWatchdog watchdog) {
        this.protocol = protocol;
        this.medium = medium;
        this.scheduler = scheduler;
        this.utm = utm;
        this.uploads = Map.copyOf(uploads);
        this.run = run;
        this.listener = listener;
        this.watchdog = watchdog;
    }

    @Override
    public String name() {
        return protocol.name();
    }

    @Override
    public boolean avoidsCollisions() {
        return protocol.avoidsCollisions();
    }

    @Override
    public Map<String, String> describe() {
        Map<String, String> m = new LinkedHashMap<>();
        m.put("protocol", protocol.name());
        if (medium != null) {
            m.put("link", medium.link().spec());
            medium.link().settings().forEach((k, v) -> m.put("link." + k, v));
        }
        protocol.parameters().forEach((k, v) -> m.put("protocol." + k, v));
        return m;
    }

    @Override
    public void start(Fleet drones) {
        fleet = drones;
        try {
            for (DroneNode node : fleet) {
                Drone d = node.drone;
                RadioMedium.DroneRadio radio = medium == null ? null : medium.open(d.id(),
                        PluginDrone.position(d, utm));
                PluginDrone p = new PluginDrone(d, run, uploads.get(d.id()), utm, scheduler, radio, listener,
                        watchdog, new MissionRecovery(d.action(), node.speedMps), protocol.name(),
                        why -> failed(node, why));
                node.protocol = p;
                p.call("start", () -> {
                    p.instance = protocol.create(p);
                    p.instance.start();
                });
            }
        } catch (IOException e) {
            close();
            throw new UncheckedIOException(e);
        }
    }

    private void failed(DroneNode node, String why) {
        String line = "protocol " + protocol.name() + " " + why + "; it no longer runs on this drone";
        node.protocol.failedBecause(line);
        listener.event("drone " + node.id + ": " + line, scheduler.clock().seconds());
        node.protocol.close();
    }

    /** The protocol on drone {@code droneId}, null when it never started there. */
    private PluginDrone on(int droneId) {
        DroneNode node = fleet.get(droneId);
        return node == null ? null : node.protocol;
    }

    private List<PluginDrone> started() {
        return fleet.stream().map(n -> n.protocol).filter(p -> p != null).toList();
    }

    @Override
    public void testStarted(long simNanos) {
        if (!closed) {
            started().forEach(p -> {
                p.testStarted(simNanos);
                p.call("testStarted", () -> p.instance.testStarted());
            });
        }
    }

    @Override
    public DroneStats stats(int droneId, long untilNanos) {
        PluginDrone p = on(droneId);
        return p == null ? DroneStats.NONE : p.stats(untilNanos);
    }

    @Override
    public String fatal() {
        String verdict = watchdog.verdict();
        return verdict == null ? null : verdict + "; the run is void";
    }

    @Override
    public boolean isHolding(int droneId) {
        PluginDrone p = on(droneId);
        return p != null && p.holding();
    }

    @Override
    public boolean emergencyLanded(int droneId) {
        PluginDrone p = on(droneId);
        return p != null && p.emergencyLanded();
    }

    @Override
    public String failure(int droneId) {
        PluginDrone p = on(droneId);
        return p == null ? "" : p.failure();
    }

    @Override
    public ProtocolView view(int droneId, long nowNanos) {
        PluginDrone p = on(droneId);
        return p == null ? ProtocolView.NONE : p.view(nowNanos);
    }

    @Override
    public ProtocolView status(int droneId, long nowNanos) {
        PluginDrone p = on(droneId);
        return p == null ? ProtocolView.NONE : p.status(nowNanos);
    }

    @Override
    public BeaconStats beaconStats() {
        if (medium == null) {
            return BeaconStats.NONE;
        }
        BeaconExchange.Stats s = medium.stats();
        long sent = started().stream().mapToLong(PluginDrone::radioSent).sum();
        return new BeaconStats(sent, s.delivered(), s.lostByModel(), s.malformed(), s.foreign(),
                medium.channelReport());
    }

    /** The test is over: every drone's last callback, then its timers and radio stop. */
    @Override
    public void close() {
        if (closed) {
            return;
        }
        closed = true;
        for (PluginDrone p : started()) {
            p.closeOrders();
            p.call("testFinished", () -> {
                if (p.instance != null) {
                    p.instance.testFinished();
                }
            });
            p.close();
        }
    }
}
