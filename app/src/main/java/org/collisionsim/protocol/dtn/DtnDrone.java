package org.collisionsim.protocol.dtn;

import java.nio.ByteBuffer;
import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.collisionsim.api.Datagram;
import org.collisionsim.api.DroneContext;
import org.collisionsim.api.DroneProtocol;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.Overlay;
import org.collisionsim.api.OwnState;
import org.collisionsim.api.ProtocolView;

/** The dissemination on one drone: its turns on the radio every hello period during the test. */
final class DtnDrone implements DroneProtocol {

    static final String WAITING = "WAITING";
    static final String HOLDING = "HOLDING";

    private final DroneContext drone;
    private final Dissemination dissemination;
    private final Duration period;

    DtnDrone(DroneContext drone, Dissemination dissemination, Duration period) {
        this.drone = drone;
        this.dissemination = dissemination;
        this.period = period;
    }

    @Override
    public void testStarted() {
        dissemination.testStarted(drone.testStartNanos());
        drone.every(period, this::turn);
    }

    private void turn() {
        for (Datagram d : drone.radio().receive()) {
            if (dissemination.receive(d.senderId(), d.receivedNanos(), d.payload())) {
                drone.log(String.format(Locale.ROOT, "got the message from drone %d after %.1f s (%d hops)",
                        dissemination.fromId(), dissemination.delayS().orElseThrow(), dissemination.hops()));
            }
        }
        for (ByteBuffer b : dissemination.turn()) {
            if (drone.radio().send(b)) {
                dissemination.countSent();
            }
        }
    }

    @Override
    public ProtocolView view(long nowNanos) {
        OwnState s = drone.state();
        List<Overlay> overlays = dissemination.holds() && s.hasPosition()
                ? List.of(new Overlay(Overlay.Kind.MARKER, "holds the message", List.of(s.position()), 0))
                : List.of();
        return new ProtocolView(dissemination.holds() ? HOLDING : WAITING, -1, overlays);
    }

    @Override
    public DroneStats stats(long untilNanos) {
        Map<String, Double> times = new LinkedHashMap<>();
        long start = drone.testStartNanos() < 0 ? untilNanos : drone.testStartNanos();
        long got = dissemination.holds() ? Math.min(untilNanos, dissemination.receivedNanos()) : untilNanos;
        times.put(WAITING, Math.max(0, got - start) / 1e9);
        times.put(HOLDING, Math.max(0, untilNanos - got) / 1e9);
        Map<String, Long> counters = new LinkedHashMap<>();
        counters.put("gotMessage", dissemination.holds() ? 1L : 0L);
        counters.put("delayMs", dissemination.delayS().map(s -> Math.round(s * 1000)).orElse(-1L));
        counters.put("hops", (long) dissemination.hops());
        counters.put("copiesHeard", dissemination.copiesHeard());
        counters.put("datagramsSent", dissemination.sent());
        return new DroneStats(times, counters);
    }
}
