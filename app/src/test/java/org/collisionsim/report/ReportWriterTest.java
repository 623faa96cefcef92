package org.collisionsim.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import javax.xml.parsers.DocumentBuilderFactory;
import org.collisionsim.api.GeoPoint;
import java.util.stream.Stream;
import org.collisionsim.link.ChannelCounters;
import org.collisionsim.link.ChannelReport;
import org.collisionsim.link.DistanceBin;
import org.collisionsim.link.Latency;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ReportWriterTest {

    @TempDir
    Path out;

    private static RunResult twoDrones() {
        TrackSample a = new TrackSample(1.23456, 39.480022916, -0.349832986, 5.004, 726_000.456, 4_373_000.123, 9.996,
                95.04, "AUTO", true, 41.2345);
        TrackSample b = new TrackSample(1.33333, 39.48, -0.34, 4.0, 726_001, 4_373_001, 10, 95, "LAND", false,
                Double.NaN);
        return Results.run("on", "completed", null, List.of(
                        Results.drone(1, 208.12345, Results.states(179, 10, 9, 10.12345), List.of(a, b)),
                        Results.drone(2, 170, Results.states(146, 0, 0, 0, 24), List.of())),
                List.of(CollisionRecord.of(1, 2, 81.23456, 3.98765, 0.31234)), 3.98765, 3.5, 0.25);
    }

    private List<String> files() throws IOException {
        try (Stream<Path> s = Files.list(out)) {
            return s.map(p -> p.getFileName().toString()).toList();
        }
    }

    @Test
    void writesEveryFileAndNothingElse() throws Exception {
        new ReportWriter().write(twoDrones(), out);

        assertThat(files()).containsExactlyInAnyOrder("summary.json", "summary.txt", "drone-1.csv", "drone-2.csv",
                "tracks.kml", "plots");
        try (Stream<Path> s = Files.list(out.resolve("plots"))) {
            assertThat(s.map(p -> p.getFileName().toString())).containsExactlyInAnyOrder("distance.png", "speed.png");
        }
    }

    @Test
    void plotsArePngsOfTheChartSizeAndTheKmlHoldsEveryTrackAndMission() throws Exception {
        RunResult r = twoDrones();
        new ReportWriter().write(r, Map.of(1, List.of(new GeoPoint(40.1, -3.1, 0), new GeoPoint(40.2, -3.2, 10))),
                out);

        BufferedImage png = ImageIO.read(out.resolve("plots/speed.png").toFile());
        assertThat(png.getWidth()).isEqualTo(RunPlots.WIDTH_PX);
        assertThat(png.getHeight()).isEqualTo(RunPlots.HEIGHT_PX);
        String kml = Files.readString(out.resolve("tracks.kml"));
        assertThat(kml).contains("<name>drone 1 mission</name>", "-3.10000000,40.10000000,0.00",
                "<name>drone 1 flown</name>", "<name>drone 2 flown</name>").doesNotContain("drone 2 mission");
        DocumentBuilderFactory.newInstance().newDocumentBuilder()
                .parse(out.resolve("tracks.kml").toFile());
    }

    @Test
    void replacesAnOlderResultWhole() throws Exception {
        Files.writeString(out.resolve("summary.json"), "x".repeat(100_000));
        Files.writeString(out.resolve("drone-1.csv"), "old");

        new ReportWriter().write(twoDrones(), out);

        assertThat(new ObjectMapper().readTree(out.resolve("summary.json").toFile()).get("scenario").asText())
                .isEqualTo("1-perpendicular");
        assertThat(Files.readAllLines(out.resolve("drone-1.csv"))).hasSize(3);
        assertThat(files()).noneMatch(n -> n.endsWith(".tmp"));
    }

    @Test
    void aFailedWriteKeepsTheOldFileAndLeavesNoTemporary() throws Exception {
        Path target = out.resolve("battery.txt");
        Files.writeString(target, "previous");

        assertThatThrownBy(() -> AtomicFiles.write(target, w -> {
            w.write("half");
            throw new IOException("disk full");
        })).isInstanceOf(IOException.class).hasMessage("disk full");

        assertThat(target).hasContent("previous");
        assertThat(files()).containsExactly("battery.txt");
    }

    @Test
    void createsTheFolder() throws Exception {
        Path nested = out.resolve("a").resolve("b");
        new ReportWriter().write(twoDrones(), nested);
        assertThat(nested.resolve("summary.txt")).exists();
    }

    @Test
    void summaryJsonFollowsTheSchema() throws Exception {
        new ReportWriter().write(twoDrones(), out);
        JsonNode root = new ObjectMapper().readTree(out.resolve("summary.json").toFile());

        List<String> keys = new ArrayList<>();
        root.fieldNames().forEachRemaining(keys::add);
        assertThat(keys).startsWith("scenario", "backend", "protocol", "speedup", "seed", "outcome", "testDurationS",
                "drones", "collisions", "minSeparationM", "minHorizontalSeparationM", "minVerticalSeparationM")
                .doesNotContain("abortReason");
        assertThat(root.get("scenario").asText()).isEqualTo("1-perpendicular");
        assertThat(root.get("backend").asText()).isEqualTo("emulated");
        assertThat(root.get("protocol").asText()).isEqualTo("on");
        assertThat(root.get("speedup").asDouble()).isEqualTo(30.0);
        assertThat(root.get("seed").isIntegralNumber()).isTrue();
        assertThat(root.get("seed").asLong()).isEqualTo(7);
        assertThat(root.get("outcome").asText()).isEqualTo("completed");
        assertThat(root.get("testDurationS").asDouble()).isEqualTo(208.123);
        assertThat(root.get("minSeparationM").asDouble()).isEqualTo(3.988);
        assertThat(root.get("minHorizontalSeparationM").asDouble()).isEqualTo(3.5);
        assertThat(root.get("minVerticalSeparationM").asDouble()).isEqualTo(0.25);

        JsonNode d1 = root.get("drones").get(0);
        assertThat(d1.get("id").asInt()).isEqualTo(1);
        assertThat(d1.get("speedMps").asDouble()).isEqualTo(10.0);
        assertThat(d1.get("flightTimeS").asDouble()).isEqualTo(208.123);
        assertThat(d1.get("landed").asBoolean()).isTrue();
        assertThat(d1.get("waypointsReached").asInt()).isEqualTo(2);
        List<String> states = new ArrayList<>();
        d1.get("stateTimesS").fieldNames().forEachRemaining(states::add);
        assertThat(states).containsExactly("NORMAL", "STAND_STILL", "MOVING_ASIDE", "GO_ON_PLEASE", "PASSING_BY",
                "EMERGENCY_LAND");
        assertThat(d1.get("stateTimesS").get("GO_ON_PLEASE").asDouble()).isEqualTo(10.123);
        assertThat(d1.has("track")).isFalse();
        assertThat(root.get("drones").get(1).get("stateTimesS").get("PASSING_BY").asDouble()).isEqualTo(24.0);

        JsonNode c = root.get("collisions").get(0);
        assertThat(c.get("drones")).hasSize(2);
        assertThat(c.get("drones").get(0).asInt()).isEqualTo(1);
        assertThat(c.get("drones").get(1).asInt()).isEqualTo(2);
        assertThat(c.get("timeS").asDouble()).isEqualTo(81.235);
        assertThat(c.get("distanceM").asDouble()).isEqualTo(4.0); // √(3.98765² + 0.31234²)
        assertThat(c.get("horizontalM").asDouble()).isEqualTo(3.988);
        assertThat(c.get("verticalM").asDouble()).isEqualTo(0.312);
        assertThat(root.get("beacons").get("delivered").asLong()).isEqualTo(98);
        assertThat(root.get("configuration").get("protocol").asText()).isEqualTo("on");
    }

    @Test
    void anAbortedRunWithOneDroneHasItsReasonAndNoSeparation() throws Exception {
        RunResult r = Results.run("off", "aborted", "drone 1 take-off failed: FAILED",
                List.of(Results.drone(1, 0, Results.states(), List.of())), List.of(), Double.NaN);
        new ReportWriter().write(r, out);
        JsonNode root = new ObjectMapper().readTree(out.resolve("summary.json").toFile());

        assertThat(root.get("outcome").asText()).isEqualTo("aborted");
        assertThat(root.get("abortReason").asText()).isEqualTo("drone 1 take-off failed: FAILED");
        assertThat(root.get("minSeparationM").isNull()).isTrue();
        assertThat(root.get("minHorizontalSeparationM").isNull()).isTrue();
        assertThat(root.get("minVerticalSeparationM").isNull()).isTrue();
        assertThat(root.get("collisions")).isEmpty();
        assertThat(out.resolve("summary.txt")).content()
                .contains("aborted (drone 1 take-off failed: FAILED)", "No collision.");
    }

    @Test
    void trackCsvHasTheHeaderAndOneRowPerSample() throws Exception {
        new ReportWriter().write(twoDrones(), out);

        assertThat(Files.readAllLines(out.resolve("drone-1.csv"))).containsExactly(
                "timeS,lat,lon,relativeAltM,utmX,utmY,groundSpeedMps,headingDeg,mode,armed,vehicleTimeS",
                "1.235,39.48002292,-0.34983299,5.00,726000.46,4373000.12,10.00,95.0,AUTO,1,41.235",
                "1.333,39.48000000,-0.34000000,4.00,726001.00,4373001.00,10.00,95.0,LAND,0,");
        assertThat(Files.readAllLines(out.resolve("drone-2.csv"))).containsExactly(
                "timeS,lat,lon,relativeAltM,utmX,utmY,groundSpeedMps,headingDeg,mode,armed,vehicleTimeS");
    }

    @Test
    void summaryTextShowsTimesAsMinutesAndSeconds() throws Exception {
        new ReportWriter().write(twoDrones(), out);

        assertThat(out.resolve("summary.txt")).content()
                .contains("Drone 1 (10.0 m/s): flight time 3:28", "Drone 2 (10.0 m/s): flight time 2:50",
                        "COLLISION between drones 1 and 2 at 1:21 (81.2 s): 4.0 m apart horizontally, 0.3 m "
                                + "vertically",
                        "minimum separation:  4.0 m\n",
                        "  horizontal:        3.5 m (of drones closer than collision.altitudeM vertically)\n",
                        "  vertical:          0.3 m (of drones closer than collision.distanceM horizontally)\n",
                        // receptions, not datagrams, add up: 98 + 1
                        "Beacons: 100 sent; 99 receptions judged by the link model: 98 delivered, 1 lost; "
                                + "1 malformed, 2 foreign\n");
    }

    @Test
    void theSeparationsReadBackAsWritten() throws Exception {
        new ReportWriter().write(twoDrones(), out);
        RunResult back = new ReportWriter().read(out.resolve("summary.json"));

        assertThat(back.collisions()).containsExactly(new CollisionRecord(1, 2, 81.235, 4.0, 3.988, 0.312));
        assertThat(back.minSeparationM()).isEqualTo(3.988);
        assertThat(back.minHorizontalSeparationM()).isEqualTo(3.5);
        assertThat(back.minVerticalSeparationM()).isEqualTo(0.25);
    }

    /** Per-beacon and shared-channel reports read back as written; a summary.json from before the percentiles too. */
    @Test
    void theRadioReportReadsBackAsWritten() throws Exception {
        for (boolean shared : new boolean[] {false, true}) {
            ChannelReport channel = new ChannelReport(shared, List.of(new ChannelCounters(1, 10, 8, 1, shared ? 1 : 0,
                    shared ? 3 : 0), new ChannelCounters(2, 9, 9, 1, 0, 0)),
                    List.of(new DistanceBin(0, 50, 17, 17), new DistanceBin(1000, Double.POSITIVE_INFINITY, 2, 0)),
                    shared ? 0 : 5, shared ? new Latency(1.1, 1.0, 2.0, 3.0, 4.5) : new Latency(0, 0, 0, 0, 0),
                    0.125, 0.25);
            RunResult r = twoDrones();
            RunResult withRadio = new RunResult(r.scenario(), r.backend(), r.protocol(), r.speedup(), r.seed(),
                    r.outcome(), r.abortReason(), r.testDurationS(), r.drones(), r.collisions(), r.minSeparationM(),
                    r.minHorizontalSeparationM(), r.minVerticalSeparationM(), new BeaconStats(19, 17, 2, 0, 0, channel),
                    r.configuration(), r.warnings(), r.pacing(), r.waits());
            new ReportWriter().write(withRadio, out);
            assertThat(new ReportWriter().read(out.resolve("summary.json")).beacons()).isEqualTo(withRadio.beacons());
            String text = Files.readString(out.resolve("summary.txt"));
            assertThat(text).contains("airtime load 12.5 % mean, 25.0 % in the busiest second")
                    .contains(shared ? "1 receptions lost by collision, 3 frames deferred" : "beyond the link's range: 5");
            assertThat(out.resolve("plots").resolve(RunPlots.DELIVERY_PNG)).isRegularFile();
        }
        String old = Files.readString(out.resolve("summary.json")).replaceFirst("\\\"sharedChannel\\\" : true,", "")
                .replaceFirst("\\\"latencyMs\\\" : \\{[^}]*\\},", "\\\"meanLatencyMs\\\" : 1.1, \\\"maxLatencyMs\\\" : 4.5,");
        assertThat(old).doesNotContain("sharedChannel").doesNotContain("p99");
        Files.writeString(out.resolve("summary.json"), old);
        ChannelReport back = new ReportWriter().read(out.resolve("summary.json")).beacons().channel();
        assertThat(back.shared()).isTrue();
        assertThat(back.latency()).isEqualTo(new Latency(1.1, Double.NaN, Double.NaN, Double.NaN, 4.5));
    }
}
