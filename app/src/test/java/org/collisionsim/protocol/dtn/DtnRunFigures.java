package org.collisionsim.protocol.dtn;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;

/**
 * A DTN run's figures from its results folder, as docs/protocols.md defines them: the drones' counters summed
 * (each source counts what it made, each destination its first deliveries, each receiver the copies it took), the
 * latencies of every drone's deliveries.csv together.
 *
 * @param deliveryRatio delivered / created
 * @param overheadRatio (relayed − delivered) / delivered, relayed counting every copy taken, deliveries included
 * @param bufferMean    the drones' time-weighted mean occupancy, averaged over the drones
 */
record DtnRunFigures(String protocol, String link, long created, long delivered, long relayed, long duplicates,
                     long droppedBuffer, long droppedTtl, double deliveryRatio, double overheadRatio,
                     double latencyMeanS, double latencyMedianS, double latencyP95S, double latencyMaxS,
                     double hopsMean, double bufferMean, long bufferMax, long bytesSent, List<Double> latenciesS) {

    static DtnRunFigures read(Path results) throws IOException {
        JsonNode summary = new ObjectMapper().readTree(results.resolve("summary.json").toFile());
        long[] sums = new long[7];
        String[] keys = {"created", "delivered", "relayed", "duplicates", "droppedBuffer", "droppedTtl", "bytesSent"};
        double buffer = 0;
        long bufferMax = 0;
        int drones = 0;
        for (JsonNode d : summary.get("drones")) {
            for (int i = 0; i < keys.length; i++) {
                sums[i] += d.get("counters").get(keys[i]).asLong();
            }
            buffer += d.get("measures").get("bufferMeanMessages").asDouble();
            bufferMax = Math.max(bufferMax, d.get("counters").get("bufferMax").asLong());
            drones++;
        }
        List<Double> latencies = new ArrayList<>();
        double hops = 0;
        try (Stream<Path> files = Files.list(results.resolve("protocol-files"))) {
            for (Path dir : files.sorted().toList()) {
                List<String> lines = Files.readAllLines(dir.resolve(DtnDrone.DELIVERIES_CSV));
                for (String line : lines.subList(1, lines.size())) {
                    String[] f = line.split(",");
                    latencies.add(Double.parseDouble(f[5]));
                    hops += Integer.parseInt(f[6]);
                }
            }
        }
        double[] l = latencies.stream().mapToDouble(Double::doubleValue).toArray();
        long delivered = sums[1];
        return new DtnRunFigures(summary.get("protocol").asText(), summary.get("configuration").get("link").asText(),
                sums[0], delivered, sums[2], sums[3], sums[4], sums[5], (double) delivered / sums[0],
                delivered == 0 ? Double.NaN : (double) (sums[2] - delivered) / delivered, Latencies.mean(l),
                Latencies.quantile(l, 0.5), Latencies.quantile(l, 0.95), Latencies.quantile(l, 1),
                l.length == 0 ? Double.NaN : hops / l.length, buffer / drones, bufferMax, sums[6], List.copyOf(latencies));
    }

    static String header() {
        return "| protocol | link | created | delivered | delivery ratio | latency mean / median / 95th / max (s) "
                + "| hops | overhead ratio | duplicates | buffer mean / max | kB sent |\n|---|---|---|---|---|---|---|---|---|---|---|";
    }

    String row() {
        return String.format(Locale.ROOT, "| %s | %s | %d | %d | %.1f %% | %.1f / %.1f / %.1f / %.1f | %.2f | %.2f | %d | %.1f / %d "
                        + "| %d |", protocol, link, created, delivered, 100 * deliveryRatio, latencyMeanS, latencyMedianS,
                latencyP95S, latencyMaxS, hopsMean, overheadRatio, duplicates, bufferMean, bufferMax, bytesSent / 1000);
    }
}
