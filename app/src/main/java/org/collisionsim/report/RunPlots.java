package org.collisionsim.report;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.geo.Geodesy;
import org.collisionsim.link.DistanceBin;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.IntervalMarker;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.ui.Layer;
import org.jfree.data.category.DefaultCategoryDataset;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * The thesis' analysis plots (figs. 28–29) of one run: every drone's horizontal distance from its start point
 * over time, and every drone's ground speed over time. Time spans a drone's flight was not in a normal flight
 * mode (the protocol's stops and move-asides, flown in GUIDED/BRAKE rather than AUTO) are shaded, so a stop, a
 * move aside and the resume show. The same charts are drawn in the desktop and written headless with every run.
 */
public final class RunPlots {

    public static final String DIR = "plots";
    public static final String DISTANCE_PNG = "distance.png";
    public static final String SPEED_PNG = "speed.png";
    public static final String DELIVERY_PNG = "delivery.png";
    public static final String WAITS_PNG = "waits.png";
    public static final int WIDTH_PX = 900;
    public static final int HEIGHT_PX = 500;

    /** Flight modes of the mission itself; any other mode during the test is the protocol acting. */
    private static final List<String> MISSION_MODES = List.of("AUTO", "LAND");
    private static final Color SHADE = new Color(255, 140, 0, 45);

    /** One colour per drone, as the map draws them. */
    public static Color droneColour(int id) {
        float hue = ((id - 1) * 0.381966f) % 1f;
        return Color.getHSBColor(hue, 0.85f, 0.80f);
    }

    public JFreeChart distance(RunResult r) {
        XYSeriesCollection data = new XYSeriesCollection();
        for (DroneResult d : r.drones()) {
            XYSeries s = new XYSeries("drone " + d.id());
            List<TrackSample> track = d.track();
            if (!track.isEmpty()) {
                GeoPoint start = point(track.get(0));
                for (TrackSample t : track) {
                    s.add(t.timeS(), Geodesy.horizontalDistanceM(start, point(t)));
                }
            }
            data.addSeries(s);
        }
        return chart("Distance from the start point", "distance (m)", data, r);
    }

    public JFreeChart speed(RunResult r) {
        XYSeriesCollection data = new XYSeriesCollection();
        for (DroneResult d : r.drones()) {
            XYSeries s = new XYSeries("drone " + d.id());
            for (TrackSample t : d.track()) {
                s.add(t.timeS(), t.groundSpeedMps());
            }
            data.addSeries(s);
        }
        return chart("Ground speed", "speed (m/s)", data, r);
    }

    /** The share of possible receptions that happened, against the distance between sender and receiver. */
    public JFreeChart delivery(RunResult r) {
        XYSeries s = new XYSeries("delivered");
        for (DistanceBin b : r.beacons().channel().byDistance()) {
            if (!Double.isInfinite(b.toM())) { // the open last bin has no middle to plot at
                s.add((b.fromM() + b.toM()) / 2, 100 * b.ratio());
            }
        }
        JFreeChart chart = ChartFactory.createXYLineChart("Delivery against distance — " + r.scenario() + ", link "
                + r.configuration().getOrDefault("link", "?"), "distance between the drones (m), 50 m bins",
                "receptions delivered (%)", new XYSeriesCollection(s), PlotOrientation.VERTICAL, false, true, false);
        XYPlot plot = chart.getXYPlot();
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(Color.LIGHT_GRAY);
        plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
        XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer(true, true);
        renderer.setSeriesStroke(0, new BasicStroke(1.8f));
        plot.setRenderer(renderer);
        return chart;
    }

    /** Who waited for whom, for how long: one bar per pair, in the order first seen ({@link Waits}). */
    public JFreeChart waits(RunResult r) {
        DefaultCategoryDataset data = new DefaultCategoryDataset();
        for (Waits.Edge e : r.waits().edges()) {
            data.addValue(e.seconds(), "waited", "drone " + e.droneId() + " for drone " + e.forId());
        }
        JFreeChart chart = ChartFactory.createBarChart("Waits — " + r.scenario() + ", longest chain "
                + r.waits().longestChain() + " drones, " + r.waits().totalRiskEpisodes() + " risk episodes", null,
                "seconds held out of its mission for that drone", data, PlotOrientation.HORIZONTAL, false, true, false);
        chart.getCategoryPlot().setBackgroundPaint(Color.WHITE);
        chart.getCategoryPlot().setRangeGridlinePaint(Color.LIGHT_GRAY);
        return chart;
    }

    /**
     * plots/distance.png and plots/speed.png in {@code outDir}, plots/delivery.png over a shared channel, and
     * plots/waits.png when a drone waited for another, each through a temporary file.
     */
    public void write(RunResult r, Path outDir) throws IOException {
        Path dir = outDir.resolve(DIR);
        writePng(distance(r), dir.resolve(DISTANCE_PNG));
        writePng(speed(r), dir.resolve(SPEED_PNG));
        if (!r.beacons().channel().byDistance().isEmpty()) {
            writePng(delivery(r), dir.resolve(DELIVERY_PNG));
        }
        if (!r.waits().edges().isEmpty()) {
            writePng(waits(r), dir.resolve(WAITS_PNG));
        }
    }

    public static void writePng(JFreeChart chart, Path target) throws IOException {
        BufferedImage image = chart.createBufferedImage(WIDTH_PX, HEIGHT_PX);
        AtomicFiles.writeBytes(target, out -> ImageIO.write(image, "png", out));
    }

    private JFreeChart chart(String title, String yLabel, XYSeriesCollection data, RunResult r) {
        JFreeChart chart = ChartFactory.createXYLineChart(title + " — " + r.scenario() + ", protocol "
                + r.protocol(), "time since the run started (s)", yLabel, data, PlotOrientation.VERTICAL,
                true, true, false);
        XYPlot plot = chart.getXYPlot();
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(Color.LIGHT_GRAY);
        plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
        XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer(true, false);
        for (int i = 0; i < r.drones().size(); i++) {
            renderer.setSeriesPaint(i, droneColour(r.drones().get(i).id()));
            renderer.setSeriesStroke(i, new BasicStroke(1.8f));
        }
        plot.setRenderer(renderer);
        for (DroneResult d : r.drones()) {
            shadeAvoidance(plot, d.track());
        }
        return chart;
    }

    /**
     * Shades the spans in which a drone flew in a mode of the protocol's (not its mission's): after the test
     * started (its first AUTO report), any airborne report in another mode.
     */
    private static void shadeAvoidance(XYPlot plot, List<TrackSample> track) {
        double from = Double.NaN;
        boolean testStarted = false;
        for (TrackSample t : track) {
            testStarted |= "AUTO".equals(t.mode());
            boolean avoiding = testStarted && !MISSION_MODES.contains(t.mode()) && airborne(t);
            if (avoiding && Double.isNaN(from)) {
                from = t.timeS();
            } else if (!avoiding && !Double.isNaN(from)) {
                plot.addDomainMarker(new IntervalMarker(from, t.timeS(), SHADE), Layer.BACKGROUND);
                from = Double.NaN;
            }
        }
    }

    private static boolean airborne(TrackSample t) {
        return t.relativeAltM() > 1;
    }

    private static GeoPoint point(TrackSample t) {
        return new GeoPoint(t.latDeg(), t.lonDeg(), t.relativeAltM());
    }

}
