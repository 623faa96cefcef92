package org.collisionsim.report;

import java.util.Locale;
import org.collisionsim.link.ChannelCounters;
import org.collisionsim.link.ChannelReport;
import org.collisionsim.link.Latency;
import org.collisionsim.link.DistanceBin;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;

/** summary.txt: what the thesis' results dialog shows, then the configuration used. */
public final class SummaryText {

    private SummaryText() {
    }

    public static String format(RunResult r) {
        StringBuilder sb = new StringBuilder();
        sb.append("CollisionSimulator results\n");
        sb.append(line("scenario", r.scenario()));
        sb.append(line("backend", r.backend()));
        sb.append(line("protocol", r.protocol()));
        sb.append(line("outcome", r.outcome() + (r.abortReason() == null ? "" : " (" + r.abortReason() + ")")));
        if (!r.protocolFailedDrones().isEmpty()) {
            sb.append(line("protocol failed on", failedDrones(r) + " (the drone flew on without it)"));
        }
        sb.append(line("test duration", minSec(r.testDurationS())));
        sb.append(line("minimum separation", Separations.metres(r.minSeparationM())));
        // how close the collision volumes came, each way (n/a: no such pair, or results older than these figures)
        sb.append(line("  horizontal", Separations.metres(r.minHorizontalSeparationM())
                + " (of drones closer than collision.altitudeM vertically)"));
        sb.append(line("  vertical", Separations.metres(r.minVerticalSeparationM())
                + " (of drones closer than collision.distanceM horizontally)"));
        if (r.pacing() != null) {
            sb.append(line("pacing", r.pacing().describe()));
        }
        sb.append('\n');
        for (DroneResult d : r.drones()) {
            sb.append(String.format(Locale.ROOT, "Drone %d (%.1f m/s): flight time %s%s, %d waypoints reached%n",
                    d.id(), d.speedMps(), minSec(d.flightTimeS()), d.landed() ? "" : " (not landed)",
                    d.waypointsReached()));
            for (Map.Entry<String, Double> e : d.stateTimesS().entrySet()) {
                sb.append(String.format(Locale.ROOT, "    %-16s %s%n", stateLabel(e.getKey()), minSec(e.getValue())));
            }
            if (d.risksSolved() > 0 || d.emergencyLanded()) {
                sb.append(String.format(Locale.ROOT, "    risks solved %d%s%n", d.risksSolved(),
                        d.emergencyLanded() ? ", emergency landing" : ""));
            }
            if (!d.counters().isEmpty()) {
                sb.append("    counters ").append(counters(d)).append('\n');
            }
            if (!d.measures().isEmpty()) {
                StringBuilder m = new StringBuilder();
                d.measures().forEach((k, v) -> m.append(m.length() == 0 ? "" : ", ").append(k).append('=')
                        .append(String.format(Locale.ROOT, "%.3f", v)));
                sb.append("    measures ").append(m).append('\n');
            }
            if (!d.protocolFailure().isEmpty()) {
                sb.append("    ").append(d.protocolFailure()).append('\n');
            }
        }
        sb.append('\n');
        if (r.collisions().isEmpty()) {
            sb.append("No collision.\n");
        }
        for (CollisionRecord c : r.collisions()) {
            sb.append(c.describe()).append('\n');
        }
        Waits waits = r.waits();
        if (waits.totalRiskEpisodes() > 0 || !waits.edges().isEmpty()) {
            String edges = waits.edges().stream().map(e -> String.format(Locale.ROOT, "%d for %d %.1f s", e.droneId(),
                    e.forId(), e.seconds())).collect(Collectors.joining("; "));
            String episodes = waits.riskEpisodes().entrySet().stream().map(e -> e.getKey() + ": " + e.getValue())
                    .collect(Collectors.joining(", "));
            // held out of its mission while its protocol dealt with that drone
            sb.append(String.format(Locale.ROOT, "Waits: %s; longest chain %d drones; risk episodes %d (%s)%n",
                    edges.isEmpty() ? "none" : edges, waits.longestChain(), waits.totalRiskEpisodes(), episodes));
        }
        BeaconStats b = r.beacons();
        if (b.sent() > 0) {
            // a datagram is judged once per other drone the medium knows: receptions, not datagrams, add up
            sb.append(String.format(Locale.ROOT, "Beacons: %d sent; %d receptions judged by the link model: "
                    + "%d delivered, %d lost; %d malformed, %d foreign%n", b.sent(), b.delivered() + b.lostByModel(),
                    b.delivered(), b.lostByModel(), b.malformed(), b.foreign()));
        }
        ChannelReport channel = b.channel();
        if (!channel.isEmpty()) {
            Latency l = channel.latency();
            String latency = !channel.shared() ? "0 ms (a per-beacon model delivers in the instant of sending)"
                    : String.format(Locale.ROOT, "%.3f ms mean, %.3f / %.3f / %.3f ms median / 90th / 99th percentile, "
                    + "%.3f ms max", l.meanMs(), l.p50Ms(), l.p90Ms(), l.p99Ms(), l.maxMs());
            sb.append(String.format(Locale.ROOT, "Channel: airtime load %.1f %% mean, %.1f %% in the busiest second; "
                    + "latency %s%n", 100 * channel.meanLoad(), 100 * channel.peakLoad(), latency));
            if (channel.shared()) {
                sb.append(String.format(Locale.ROOT, "    %d receptions lost by collision, %d frames deferred%n",
                        channel.lostByCollision(), channel.deferred()));
            }
            for (ChannelCounters c : channel.perDrone()) {
                String contention = !channel.shared() ? ""
                        : String.format(Locale.ROOT, ", %d by collision, %d deferred", c.lostByCollision(), c.deferred());
                sb.append(String.format(Locale.ROOT, "    drone %d: %d sent, %d received, %d lost by propagation%s%n",
                        c.node(), c.sent(), c.received(), c.lostByPropagation(), contention));
            }
            sb.append("Delivery by distance:\n");
            for (DistanceBin d : channel.byDistance()) {
                String range = Double.isInfinite(d.toM()) ? String.format(Locale.ROOT, "%.0f m or more", d.fromM())
                        : String.format(Locale.ROOT, "%.0f - %.0f m", d.fromM(), d.toM());
                sb.append(String.format(Locale.ROOT, "    %-14s %5.1f %% of %d%n", range + ":", 100 * d.ratio(),
                        d.attempts()));
            }
            if (channel.beyondRange() > 0) {
                sb.append(String.format(Locale.ROOT, "    beyond the link's range: %d (not delivered)%n",
                        channel.beyondRange()));
            }
        }
        if (!r.warnings().isEmpty()) {
            sb.append("\nWarnings\n");
            r.warnings().forEach(w -> sb.append("    ").append(w).append('\n'));
        }
        sb.append("\nConfiguration\n");
        r.configuration().forEach((k, v) -> sb.append(String.format(Locale.ROOT, "    %s = %s%n", k, v)));
        return sb.toString();
    }

    /** The drones the protocol failed on, in words: "drone 1", "drones 1, 3". */
    public static String failedDrones(RunResult r) {
        List<Integer> ids = r.protocolFailedDrones();
        return (ids.size() == 1 ? "drone " : "drones ")
                + ids.stream().map(String::valueOf).collect(Collectors.joining(", "));
    }

    /** A drone's protocol counters as {@code name=value, ...}, in the protocol's order. */
    public static String counters(DroneResult d) {
        StringBuilder sb = new StringBuilder();
        d.counters().forEach((k, v) -> sb.append(sb.length() == 0 ? "" : ", ").append(k).append('=').append(v));
        return sb.toString();
    }

    private static String line(String key, String value) {
        return String.format(Locale.ROOT, "%-20s %s%n", key + ":", value);
    }

    /** The thesis' results dialog names the states this way. */
    private static String stateLabel(String state) {
        return switch (state) {
            case "NORMAL" -> "Normal flight";
            case "STAND_STILL" -> "Stand still";
            case "MOVING_ASIDE" -> "Moving aside";
            case "GO_ON_PLEASE" -> "Go on please";
            case "PASSING_BY" -> "Passing by";
            case "EMERGENCY_LAND" -> "Emergency land";
            default -> state;
        };
    }

    /** m:ss, as in the thesis tables, with the seconds too. */
    public static String minSec(double seconds) {
        if (Double.isNaN(seconds)) {
            return "n/a";
        }
        long s = Math.round(seconds);
        return String.format(Locale.ROOT, "%d:%02d (%.1f s)", s / 60, s % 60, seconds);
    }
}
