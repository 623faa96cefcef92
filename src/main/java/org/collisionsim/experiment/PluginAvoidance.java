package org.collisionsim.experiment;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.collisionsim.avoidance.BeaconExchange;
import org.collisionsim.clock.SimScheduler;
import org.collisionsim.geo.Utm;
import org.collisionsim.mavlink.Drone;
import org.collisionsim.mission.MissionItem;
import org.collisionsim.protocol.DroneProtocol;
import org.collisionsim.protocol.DroneStats;
import org.collisionsim.protocol.Protocol;
import org.collisionsim.protocol.ProtocolView;
import org.collisionsim.report.BeaconStats;

/**
 * A protocol plug-in in a run: one {@link DroneProtocol} per drone, made once every drone has a GPS fix, each with
 * its own {@link Strand} of callbacks, its radio on the medium it is given (none when the protocol uses no radio),
 * its timers and orders. A plug-in that throws or blocks on a drone is reported once and stops on that
 * drone only. A drone the protocol never started on, or failed on, reports nothing.
 */
public final class PluginAvoidance implements Avoidance {

    private final Protocol protocol;
    private final RadioMedium medium;
    private final SimScheduler scheduler;
    private final Utm utm;
    private final Map<Integer, List<MissionItem>> uploads;
    private final ExperimentListener listener;
    private final CallbackGuard guard;
    private final List<PluginDrone> drones = new ArrayList<>();
    /** The same, by drone id: the experiment thread asks about drones at its wake-ups. */
    private final Map<Integer, PluginDrone> byId = new HashMap<>();
    private final Map<Integer, String> failures = new ConcurrentHashMap<>();
    private boolean closed;

    /**
     * @param medium  where the radios meet (e.g. the Broker, bound before the vehicles boot so a taken port fails
     *                at once), or null when the protocol uses no radio; its owner closes it
     * @param uploads the mission each drone flies, as uploaded (seq 0 home), by drone id
     * @param guard   runs the plug-in's callbacks; its owner closes it after the results are built
     */
    PluginAvoidance(Protocol protocol, RadioMedium medium, SimScheduler scheduler, Utm utm,
                           Map<Integer, List<MissionItem>> uploads, ExperimentListener listener, CallbackGuard guard) {
        this.protocol = protocol;
        this.medium = medium;
        this.scheduler = scheduler;
        this.utm = utm;
        this.uploads = Map.copyOf(uploads);
        this.listener = listener;
        this.guard = guard;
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
    public synchronized void start(List<Drone> fleet) {
        try {
            for (Drone d : fleet) {
                RadioMedium.DroneRadio radio = medium == null ? null : medium.open(d.id(),
                        PluginDrone.position(d, utm));
                Strand strand = guard.strand(why -> failed(d.id(), why));
                PluginDrone p = new PluginDrone(d, uploads.get(d.id()), utm, scheduler, strand, radio, listener);
                drones.add(p);
                byId.put(d.id(), p);
                p.submit("start", () -> {
                    p.instance = protocol.create(p);
                    p.instance.start();
                });
            }
        } catch (IOException e) {
            close();
            throw new UncheckedIOException(e);
        }
    }

    private void failed(int droneId, String why) {
        String line = "protocol " + protocol.name() + " " + why + "; it no longer runs on this drone";
        failures.put(droneId, line);
        listener.event("drone " + droneId + ": " + line, scheduler.clock().seconds());
        PluginDrone p = byId(droneId);
        if (p != null) {
            p.close();
        }
    }

    private synchronized PluginDrone byId(int droneId) {
        return byId.get(droneId);
    }

    @Override
    public synchronized void testStarted(long simNanos) {
        if (!closed) {
            drones.forEach(p -> {
                p.testStarted(simNanos);
                p.submit("testStarted", () -> p.instance.testStarted());
            });
        }
    }

    /** Asks the drone's protocol on its strand; the fallback when it never started or failed. */
    private <T> T ask(int droneId, String what, java.util.function.Function<DroneProtocol, T> question, T fallback) {
        PluginDrone p = byId(droneId);
        if (p == null) {
            return fallback;
        }
        return p.strand().query(what, () -> {
            DroneProtocol instance = p.instance;
            return instance == null ? fallback : question.apply(instance);
        }, fallback, guard.limit());
    }

    private DroneStats stats(int droneId, long untilNanos) {
        return ask(droneId, "stats", d -> d.stats(untilNanos), DroneStats.NONE);
    }

    @Override
    public Map<String, Double> stateTimesS(int droneId, long untilNanos) {
        return stats(droneId, untilNanos).stateTimesS();
    }

    @Override
    public Map<String, Long> counters(int droneId, long untilNanos) {
        return stats(droneId, untilNanos).counters();
    }

    @Override
    public int risksSolved(int droneId) {
        // The counter does not depend on the end time.
        return (int) (long) stats(droneId, scheduler.clock().nanos()).counters()
                .getOrDefault(DroneStats.RISKS_SOLVED, 0L);
    }

    @Override
    public boolean isHolding(int droneId) {
        PluginDrone p = byId(droneId);
        return p != null && p.holding();
    }

    @Override
    public boolean emergencyLanded(int droneId) {
        PluginDrone p = byId(droneId);
        return p != null && p.emergencyLanded();
    }

    @Override
    public String failure(int droneId) {
        return failures.getOrDefault(droneId, "");
    }

    @Override
    public ProtocolView view(int droneId, long nowNanos) {
        return ask(droneId, "view", d -> d.view(nowNanos), ProtocolView.NONE);
    }

    @Override
    public BeaconStats beaconStats() {
        if (medium == null) {
            return BeaconStats.NONE;
        }
        BeaconExchange.Stats s = medium.stats();
        long sent;
        synchronized (this) {
            sent = drones.stream().mapToLong(PluginDrone::radioSent).sum();
        }
        return new BeaconStats(sent, s.delivered(), s.lostByModel(), s.malformed(), s.foreign(),
                medium.channelReport());
    }

    /** The test is over: every drone's last callback, then its timers and radio stop. */
    @Override
    public void close() {
        List<PluginDrone> all;
        synchronized (this) {
            if (closed) {
                return;
            }
            closed = true;
            all = List.copyOf(drones);
        }
        for (PluginDrone p : all) {
            p.closeOrders();
            p.submit("testFinished", () -> {
                if (p.instance != null) {
                    p.instance.testFinished();
                }
            });
        }
        for (PluginDrone p : all) {
            p.strand().query("testFinished", () -> true, false, guard.limit()); // waits for it
            p.close();
        }
    }
}
