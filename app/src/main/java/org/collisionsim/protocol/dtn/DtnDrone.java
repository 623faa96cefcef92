package org.collisionsim.protocol.dtn;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.collisionsim.api.DroneContext;
import org.collisionsim.api.DroneProtocol;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.Overlay;
import org.collisionsim.api.OwnState;
import org.collisionsim.api.ProtocolView;
import org.collisionsim.api.Timer;

/**
 * A DTN router on one drone: the node ({@link DtnNode}) on the drone's timers and radio, and its traffic generator.
 * The hello and tick timers start at random phases (the drone's own random numbers), so that drones that start
 * together do not all send at the same instant (docs/link.md, "Synchronised beacons"). The drone makes messages
 * from the test's start until it lands (or {@code dtn.trafficStopS}); it carries, relays and takes messages until
 * the test ends, landed or not. It never touches the flight.
 */
final class DtnDrone implements DroneProtocol {

    static final String CARRYING = "CARRYING";
    static final String EMPTY = "EMPTY";
    static final String DELIVERIES_CSV = "deliveries.csv";
    static final String CREATED_CSV = "created.csv";

    private final DroneContext drone;
    private final DtnSettings settings;
    private final DtnNode node;
    private final List<Timer> timers = new ArrayList<>();
    private Traffic traffic;
    private boolean creating;

    DtnDrone(DroneContext drone, DtnSettings settings, Router router) {
        this.drone = drone;
        this.settings = settings;
        this.node = new DtnNode(drone.droneId(), settings, router, new DtnNode.Air() {
            @Override
            public boolean broadcast(ByteBuffer payload) {
                return drone.radio().send(payload);
            }

            @Override
            public boolean sendTo(int droneId, ByteBuffer payload) {
                return drone.radio().sendTo(droneId, payload);
            }
        });
    }

    @Override
    public void testStarted() {
        node.start(drone.nowNanos());
        periodic(settings.helloPeriodNanos(), () -> node.hello(drone.nowNanos()));
        periodic(settings.tickNanos(), () -> node.tick(drone.nowNanos(), drone.radio().receive()));
        traffic = new Traffic(drone.random(), settings.arrivals(), settings.messageIntervalS(), drone.droneId(),
                drone.droneCount());
        if (traffic.active()) {
            creating = true;
            timers.add(drone.after(Duration.ofNanos(traffic.firstGapNanos()), this::create));
        }
    }

    /** Every {@code periodNanos}, from a random phase within the first period. */
    private void periodic(long periodNanos, Runnable task) {
        Duration phase = Duration.ofNanos((long) (drone.random().nextDouble() * periodNanos));
        timers.add(drone.after(phase, () -> timers.add(drone.every(Duration.ofNanos(periodNanos), task))));
    }

    private void create() {
        long now = drone.nowNanos();
        if (!creating) {
            return;
        }
        if (settings.trafficStopS() > 0 && now - drone.testStartNanos() >= settings.trafficStopS() * 1e9) {
            creating = false;
            return;
        }
        node.create(now, traffic.destination());
        timers.add(drone.after(Duration.ofNanos(traffic.nextGapNanos()), this::create));
    }

    /** Its flight is over: it makes no more messages, and goes on carrying and relaying until the test ends. */
    @Override
    public void landed() {
        creating = false;
    }

    @Override
    public void testFinished() {
        long now = drone.nowNanos();
        node.finish(now);
        timers.forEach(Timer::cancel);
        write(CREATED_CSV, createdCsv());
        write(DELIVERIES_CSV, deliveriesCsv());
    }

    private void write(String name, String text) {
        try {
            Files.writeString(drone.resultFile(name), text, StandardCharsets.UTF_8);
        } catch (IOException | RuntimeException e) {
            drone.log("could not write " + name + ": " + e.getMessage());
        }
    }

    private String seconds(long nanos) {
        return String.format(Locale.ROOT, "%.3f", (nanos - drone.testStartNanos()) / 1e9);
    }

    /** Every message it made: id, source, destination, made (s since the test's start), lifetime (s), body bytes. */
    String createdCsv() {
        StringBuilder sb = new StringBuilder("message,source,destination,createdS,ttlS,bytes\n");
        for (Message m : node.created()) {
            sb.append(m.id()).append(',').append(m.id().source()).append(',').append(m.destination()).append(',')
                    .append(seconds(m.createdNanos())).append(',')
                    .append(String.format(Locale.ROOT, "%.3f", m.lifetimeNanos() / 1e9)).append(',')
                    .append(m.bodyBytes()).append('\n');
        }
        return sb.toString();
    }

    /** Every message delivered to it, first copies only: times in s since the test's start, latency in s. */
    String deliveriesCsv() {
        StringBuilder sb = new StringBuilder("message,source,destination,createdS,deliveredS,latencyS,hops,from\n");
        for (Delivery d : node.deliveries()) {
            sb.append(d.id()).append(',').append(d.id().source()).append(',').append(d.destination()).append(',')
                    .append(seconds(d.createdNanos())).append(',').append(seconds(d.deliveredNanos())).append(',')
                    .append(String.format(Locale.ROOT, "%.3f", d.latencyS())).append(',').append(d.hops())
                    .append(',').append(d.fromId()).append('\n');
        }
        return sb.toString();
    }

    @Override
    public ProtocolView view(long nowNanos) {
        OwnState s = drone.state();
        int held = node.store().size();
        List<Overlay> overlays = held > 0 && s.hasPosition()
                ? List.of(new Overlay(Overlay.Kind.MARKER, "carries " + held + " messages", List.of(s.position()), 0))
                : List.of();
        return new ProtocolView(held > 0 ? CARRYING : EMPTY, -1, overlays);
    }

    @Override
    public DroneStats stats(long untilNanos) {
        long start = drone.testStartNanos() < 0 ? untilNanos : drone.testStartNanos();
        long flight = Math.max(0, untilNanos - start);
        Map<String, Double> times = new LinkedHashMap<>();
        times.put(DroneStats.NORMAL, flight / 1e9); // it never touches the flight
        times.put(CARRYING, Math.min(flight, node.store().carryingNanos()) / 1e9);
        DtnNode.Counts c = node.counts();
        Map<String, Long> counters = new LinkedHashMap<>();
        counters.put("created", c.created);
        counters.put("delivered", c.delivered);
        counters.put("relayed", c.relayed);
        counters.put("duplicates", c.duplicates);
        counters.put("droppedTtl", c.droppedTtl);
        counters.put("droppedBuffer", c.droppedBuffer);
        counters.put("droppedImmunity", c.droppedImmunity);
        counters.put("messagesSent", c.messagesSent);
        counters.put("hellosSent", c.hellosSent);
        counters.put("summaryRequestsSent", c.summaryRequestsSent);
        counters.put("summaryPartsSent", c.summaryPartsSent);
        counters.put("bytesSent", c.bytesSent);
        counters.put("bufferMax", (long) node.store().maxOccupancy());
        counters.put("malformed", c.malformed);
        Map<String, Double> measures = new LinkedHashMap<>();
        double[] latencies = node.deliveries().stream().mapToDouble(Delivery::latencyS).toArray();
        if (latencies.length > 0) {
            measures.put("latencyMeanS", Latencies.mean(latencies));
            measures.put("latencyMedianS", Latencies.quantile(latencies, 0.5));
            measures.put("latencyP95S", Latencies.quantile(latencies, 0.95));
            measures.put("latencyMaxS", Latencies.quantile(latencies, 1));
            measures.put("hopsMean", node.deliveries().stream().mapToDouble(Delivery::hops).average().orElseThrow());
        }
        measures.put("bufferMeanMessages", node.store().meanOccupancy(node.startNanos()));
        return new DroneStats(times, counters, measures);
    }

    DtnNode node() {
        return node;
    }
}
