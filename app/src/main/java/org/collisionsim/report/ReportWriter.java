package org.collisionsim.report;

import org.collisionsim.clock.EventLoop;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import org.collisionsim.link.ChannelCounters;
import org.collisionsim.link.ChannelReport;
import org.collisionsim.link.Latency;
import org.collisionsim.link.DistanceBin;
import java.util.Locale;
import java.util.Map;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.InputException;

/**
 * Writes a run's results into its output folder: summary.txt, summary.json, one drone-&lt;id&gt;.csv each,
 * plots/distance.png and plots/speed.png, and tracks.kml.
 */
public final class ReportWriter {

    private final ObjectMapper json = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
    private final RunPlots plots = new RunPlots();
    private final TracksKml kml = new TracksKml();

    /**
     * Makes sure the results can be written before anything flies: the folder is created and a file written and
     * removed in it. Anything in the way is one line naming the folder.
     */
    public static void checkWritable(Path outDir) throws InputException {
        try {
            Files.createDirectories(outDir);
            Files.delete(Files.createTempFile(outDir, ".writable", ".tmp"));
        } catch (IOException | UnsupportedOperationException e) {
            throw new InputException(outDir, "results folder cannot be created or written: " + reason(e));
        }
    }

    /**
     * Writes every file, each complete or not at all (a temporary file and a rename); a file that cannot be
     * written does not stop the others, and the error names the files that failed.
     */
    public void write(RunResult result, Path outDir) throws IOException {
        write(result, Map.of(), outDir);
    }

    /**
     * As {@link #write(RunResult, Path)}, with the missions drawn in tracks.kml beside the tracks.
     *
     * @param missions per drone id, its uploaded mission's positions
     */
    public void write(RunResult result, Map<Integer, List<GeoPoint>> missions, Path outDir) throws IOException {
        List<String> failed = new ArrayList<>();
        IOException first = null;
        for (DroneResult d : result.drones()) {
            first = write(outDir.resolve("drone-" + d.id() + ".csv"), w -> {
                w.write("timeS,lat,lon,relativeAltM,utmX,utmY,groundSpeedMps,headingDeg,mode,armed,vehicleTimeS\n");
                StringBuilder line = new StringBuilder(96);
                for (TrackSample s : d.track()) {
                    line.setLength(0);
                    FixedPoint.append(line, s.timeS(), 3).append(',');
                    FixedPoint.append(line, s.latDeg(), 8).append(',');
                    FixedPoint.append(line, s.lonDeg(), 8).append(',');
                    FixedPoint.append(line, s.relativeAltM(), 2).append(',');
                    FixedPoint.append(line, s.utmEastingM(), 2).append(',');
                    FixedPoint.append(line, s.utmNorthingM(), 2).append(',');
                    FixedPoint.append(line, s.groundSpeedMps(), 2).append(',');
                    FixedPoint.append(line, s.headingDeg(), 1).append(',').append(s.mode()).append(',')
                            .append(s.armed() ? '1' : '0').append(',');
                    if (!Double.isNaN(s.vehicleTimeS())) {
                        FixedPoint.append(line, s.vehicleTimeS(), 3);
                    }
                    line.append('\n');
                    w.append(line);
                }
            }, failed, first);
        }
        first = write(outDir.resolve("summary.json"), w -> json.writeValue(w, toJson(result)), failed, first);
        first = step("plots", () -> plots.write(result, outDir), failed, first);
        first = step("tracks.kml", () -> kml.write(result, missions, outDir), failed, first);
        first = write(outDir.resolve("summary.txt"), w -> w.write(SummaryText.format(result)), failed, first);
        if (first != null) {
            throw new IOException("cannot write " + String.join(", ", failed) + ": " + reason(first), first);
        }
    }

    /** Writes one file; on failure records it and returns the first failure so far. */
    private static IOException write(Path file, AtomicFiles.Content content, List<String> failed,
                                     IOException first) {
        return step(file.toString(), () -> AtomicFiles.write(file, content), failed, first);
    }

    /** A writer of one or more files (each atomic itself). */
    private interface Output {
        void write() throws IOException;
    }

    /** Runs one output; on failure records what it writes and returns the first failure so far. */
    private static IOException step(String what, Output output, List<String> failed, IOException first) {
        try {
            output.write();
            return first;
        } catch (IOException e) {
            failed.add(what);
            return first != null ? first : e;
        }
    }

    /** What went wrong, without the path (the message names the file itself): "No space left on device". */
    private static String reason(Exception e) {
        if (e instanceof FileSystemException f) {
            return f.getReason() != null ? f.getReason()
                    : f.getClass().getSimpleName().replace("Exception", "").replaceAll("(?<=[a-z])(?=[A-Z])", " ")
                    .toLowerCase(Locale.ROOT);
        }
        return e.getMessage() != null ? e.getMessage() : e.getClass().getSimpleName();
    }

    /** summary.json's tree: the schema of the headless-experiment issue, plus the configuration and counts. */
    public ObjectNode toJson(RunResult r) {
        ObjectNode root = json.createObjectNode();
        root.put("scenario", r.scenario());
        root.put("backend", r.backend());
        root.put("protocol", r.protocol());
        if (Double.isNaN(r.speedup())) {
            root.putNull("speedup"); // virtual time has no pace
        } else {
            root.put("speedup", r.speedup());
        }
        root.put("seed", r.seed());
        root.put("outcome", r.outcome());
        if (r.abortReason() != null) {
            root.put("abortReason", r.abortReason());
        }
        root.put("testDurationS", round(r.testDurationS()));
        ArrayNode drones = root.putArray("drones");
        for (DroneResult d : r.drones()) {
            ObjectNode n = drones.addObject();
            n.put("id", d.id());
            n.put("speedMps", d.speedMps());
            n.put("flightTimeS", round(d.flightTimeS()));
            n.put("landed", d.landed());
            n.put("waypointsReached", d.waypointsReached());
            ObjectNode st = n.putObject("stateTimesS");
            d.stateTimesS().forEach((k, v) -> st.put(k, round(v)));
            n.put("risksSolved", d.risksSolved());
            n.put("emergencyLanded", d.emergencyLanded());
            ObjectNode counters = n.putObject("counters");
            d.counters().forEach(counters::put);
            if (!d.measures().isEmpty()) {
                ObjectNode measures = n.putObject("measures");
                d.measures().forEach(measures::put);
            }
            if (!d.protocolFailure().isEmpty()) {
                n.put("protocolFailure", d.protocolFailure());
            }
            n.put("mavlinkResends", d.mavlinkResends());
        }
        ArrayNode collisions = root.putArray("collisions");
        for (CollisionRecord c : r.collisions()) {
            ObjectNode n = collisions.addObject();
            n.putArray("drones").add(c.droneA()).add(c.droneB());
            n.put("timeS", round(c.timeS()));
            n.put("distanceM", round(c.distanceM()));
            putRounded(n, "horizontalM", c.horizontalM());
            putRounded(n, "verticalM", c.verticalM());
        }
        putRounded(root, "minSeparationM", r.minSeparationM());
        putRounded(root, "minHorizontalSeparationM", r.minHorizontalSeparationM());
        putRounded(root, "minVerticalSeparationM", r.minVerticalSeparationM());
        root.put("protocolFailures", r.protocolFailedDrones().size()); // each such drone's protocolFailure says why
        ObjectNode beacons = root.putObject("beacons");
        beacons.put("sent", r.beacons().sent());
        beacons.put("delivered", r.beacons().delivered());
        beacons.put("lostByModel", r.beacons().lostByModel());
        beacons.put("malformed", r.beacons().malformed());
        beacons.put("foreign", r.beacons().foreign());
        ChannelReport channel = r.beacons().channel();
        if (!channel.isEmpty()) {
            beacons.put("sharedChannel", channel.shared());
            if (channel.shared()) {
                beacons.put("lostByCollision", channel.lostByCollision());
                beacons.put("deferred", channel.deferred());
            }
            Latency l = channel.latency();
            ObjectNode latency = beacons.putObject("latencyMs");
            putRounded(latency, "mean", l.meanMs());
            putRounded(latency, "p50", l.p50Ms());
            putRounded(latency, "p90", l.p90Ms());
            putRounded(latency, "p99", l.p99Ms());
            putRounded(latency, "max", l.maxMs());
            putRounded(beacons, "meanAirtimeLoad", channel.meanLoad());
            putRounded(beacons, "peakAirtimeLoad", channel.peakLoad());
            beacons.put("beyondRange", channel.beyondRange());
            ArrayNode perDrone = beacons.putArray("channel");
            for (ChannelCounters c : channel.perDrone()) {
                perDrone.addObject().put("drone", c.node()).put("sent", c.sent()).put("received", c.received())
                        .put("lostByPropagation", c.lostByPropagation()).put("lostByCollision", c.lostByCollision())
                        .put("deferred", c.deferred());
            }
            ArrayNode byDistance = beacons.putArray("byDistance");
            for (DistanceBin b : channel.byDistance()) {
                ObjectNode n = byDistance.addObject().put("fromM", b.fromM());
                if (Double.isInfinite(b.toM())) {
                    n.putNull("toM");
                } else {
                    n.put("toM", b.toM());
                }
                n.put("attempts", b.attempts()).put("delivered", b.delivered());
            }
        }
        ObjectNode waits = root.putObject("waits");
        waits.put("longestChain", r.waits().longestChain());
        ArrayNode edges = waits.putArray("edges");
        for (Waits.Edge e : r.waits().edges()) {
            edges.addObject().put("drone", e.droneId()).put("waitsFor", e.forId()).put("s", e.seconds());
        }
        ObjectNode episodes = waits.putObject("riskEpisodes");
        r.waits().riskEpisodes().forEach((id, n) -> episodes.put(Integer.toString(id), n));
        ObjectNode cfg = root.putObject("configuration");
        for (Map.Entry<String, String> e : r.configuration().entrySet()) {
            cfg.put(e.getKey(), e.getValue());
        }
        ArrayNode warnings = root.putArray("warnings");
        r.warnings().forEach(warnings::add);
        if (r.pacing() != null) {
            // how the host kept up, not what the run computed: a paced run and its virtual twin differ only here
            ObjectNode pacing = root.putObject("pacing");
            pacing.put("requestedSpeedup", r.pacing().requestedSpeedup());
            pacing.put("achievedSpeedup", round(r.pacing().achievedSpeedup()));
            pacing.put("maxLagWallS", round(r.pacing().maxLagWallS()));
        }
        return root;
    }

    /** The waits of a summary.json; none in results written before they were recorded. */
    private static Waits waits(JsonNode w) {
        if (!w.isObject()) {
            return Waits.NONE;
        }
        List<Waits.Edge> edges = new ArrayList<>();
        for (JsonNode e : w.path("edges")) {
            edges.add(new Waits.Edge(e.path("drone").asInt(), e.path("waitsFor").asInt(), e.path("s").asDouble()));
        }
        Map<Integer, Integer> episodes = new LinkedHashMap<>();
        w.path("riskEpisodes").fields().forEachRemaining(e -> episodes.put(Integer.parseInt(e.getKey()),
                e.getValue().asInt()));
        return new Waits(edges, w.path("longestChain").asInt(), episodes);
    }

    /** Reads a summary.json back (without the tracks, which live in drone-&lt;id&gt;.csv). */
    public RunResult read(Path summaryJson) throws IOException {
        JsonNode r = json.readTree(summaryJson.toFile());
        List<DroneResult> drones = new ArrayList<>();
        for (JsonNode d : r.path("drones")) {
            Map<String, Double> states = new LinkedHashMap<>();
            d.path("stateTimesS").fields().forEachRemaining(e -> states.put(e.getKey(), e.getValue().asDouble()));
            Map<String, Long> counters = new LinkedHashMap<>();
            d.path("counters").fields().forEachRemaining(e -> counters.put(e.getKey(), e.getValue().asLong()));
            Map<String, Double> measures = new LinkedHashMap<>();
            d.path("measures").fields().forEachRemaining(e -> measures.put(e.getKey(), e.getValue().asDouble()));
            drones.add(new DroneResult(d.path("id").asInt(), d.path("speedMps").asDouble(),
                    d.path("flightTimeS").asDouble(), d.path("landed").asBoolean(), d.path("waypointsReached").asInt(),
                    states, d.path("risksSolved").asInt(), d.path("emergencyLanded").asBoolean(), List.of(), counters,
                    d.path("protocolFailure").asText(""), d.path("mavlinkResends").asLong(), measures));
        }
        List<CollisionRecord> collisions = new ArrayList<>();
        for (JsonNode c : r.path("collisions")) {
            // horizontalM and verticalM are NaN in results written before they were recorded
            collisions.add(new CollisionRecord(c.path("drones").path(0).asInt(), c.path("drones").path(1).asInt(),
                    c.path("timeS").asDouble(), c.path("distanceM").asDouble(), number(c.path("horizontalM")),
                    number(c.path("verticalM"))));
        }
        JsonNode b = r.path("beacons");
        Map<String, String> configuration = new LinkedHashMap<>();
        r.path("configuration").fields().forEachRemaining(e -> configuration.put(e.getKey(), e.getValue().asText()));
        List<String> warnings = new ArrayList<>();
        r.path("warnings").forEach(w -> warnings.add(w.asText()));
        JsonNode p = r.path("pacing");
        EventLoop.Pacing pacing = p.isObject() ? new EventLoop.Pacing(p.path("requestedSpeedup").asDouble(),
                p.path("achievedSpeedup").asDouble(), p.path("maxLagWallS").asDouble()) : null;
        return new RunResult(r.path("scenario").asText(), r.path("backend").asText(), r.path("protocol").asText(),
                r.path("speedup").isNumber() ? r.path("speedup").asDouble() : Double.NaN, r.path("seed").asLong(), r.path("outcome").asText(),
                r.hasNonNull("abortReason") ? r.get("abortReason").asText() : null, r.path("testDurationS").asDouble(),
                drones, collisions, number(r.path("minSeparationM")), number(r.path("minHorizontalSeparationM")),
                number(r.path("minVerticalSeparationM")),
                new BeaconStats(b.path("sent").asLong(), b.path("delivered").asLong(), b.path("lostByModel").asLong(),
                        b.path("malformed").asLong(), b.path("foreign").asLong(), channel(b)),
                configuration, warnings, pacing, waits(r.path("waits")));
    }

    private static ChannelReport channel(JsonNode beacons) {
        if (!beacons.has("channel")) {
            return ChannelReport.NONE;
        }
        List<ChannelCounters> perDrone = new ArrayList<>();
        for (JsonNode c : beacons.path("channel")) {
            perDrone.add(new ChannelCounters(c.path("drone").asInt(), c.path("sent").asLong(),
                    c.path("received").asLong(), c.path("lostByPropagation").asLong(),
                    c.path("lostByCollision").asLong(), c.path("deferred").asLong()));
        }
        List<DistanceBin> byDistance = new ArrayList<>();
        for (JsonNode b : beacons.path("byDistance")) {
            byDistance.add(new DistanceBin(b.path("fromM").asDouble(),
                    b.path("toM").isNumber() ? b.path("toM").asDouble() : Double.POSITIVE_INFINITY,
                    b.path("attempts").asLong(), b.path("delivered").asLong()));
        }
        JsonNode l = beacons.path("latencyMs");
        Latency latency = l.isObject() ? new Latency(number(l.path("mean")), number(l.path("p50")),
                number(l.path("p90")), number(l.path("p99")), number(l.path("max")))
                // results written before the percentiles: a shared channel's mean and maximum
                : new Latency(number(beacons.path("meanLatencyMs")), Double.NaN, Double.NaN, Double.NaN,
                        number(beacons.path("maxLatencyMs")));
        // results written before per-beacon models had a report were all of shared channels
        boolean shared = beacons.path("sharedChannel").asBoolean(!beacons.has("sharedChannel"));
        return new ChannelReport(shared, perDrone, byDistance, beacons.path("beyondRange").asLong(), latency,
                number(beacons.path("meanAirtimeLoad")), number(beacons.path("peakAirtimeLoad")));
    }

    /** A figure rounded to 3 decimals, or null when there is none (NaN). */
    private static void putRounded(ObjectNode n, String key, double v) {
        if (Double.isNaN(v)) {
            n.putNull(key);
        } else {
            n.put(key, round(v));
        }
    }

    /** A figure, NaN when null or absent (a field older results do not have). */
    private static double number(JsonNode n) {
        return n.isNumber() ? n.asDouble() : Double.NaN;
    }

    private static double round(double v) {
        return Math.round(v * 1000) / 1000.0;
    }
}
