package org.collisionsim.report;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYBarRenderer;
import org.jfree.data.statistics.HistogramDataset;

/**
 * A PNG histogram of a scenario's Δt over its seeds, one series per drone. Java2D draws it off screen: without a
 * display (a cluster node, CI) AWT is headless by itself.
 */
final class DeltaHistogram {

    private static final int WIDTH = 800;
    private static final int HEIGHT = 500;

    private DeltaHistogram() {
    }

    /** Writes nothing when no seed has both runs completed. */
    static void write(BatteryReport.ScenarioRuns s, Path png) throws IOException {
        Map<Integer, List<Double>> byDrone = new TreeMap<>();
        for (BatteryStatistics.SeedPair p : s.pairs()) {
            if (p.comparable()) {
                new BatteryReport.Entry(s.name(), p.withAvoidance(), p.withoutAvoidance()).deltaS()
                        .forEach((id, d) -> byDrone.computeIfAbsent(id, k -> new ArrayList<>()).add(d));
            }
        }
        if (byDrone.isEmpty()) {
            return;
        }
        double lowest = byDrone.values().stream().flatMap(List::stream).mapToDouble(Double::doubleValue).min().orElse(0);
        double highest = byDrone.values().stream().flatMap(List::stream).mapToDouble(Double::doubleValue).max().orElse(0);
        // every Δt alike: bars over a second around them
        double pad = highest - lowest < 1 ? 0.5 : 0;
        double min = lowest - pad;
        double max = highest + pad;
        int n = byDrone.values().stream().mapToInt(List::size).max().orElse(1);
        int bins = Math.max(5, Math.min(40, (int) Math.ceil(Math.sqrt(n) * 2)));
        HistogramDataset data = new HistogramDataset();
        byDrone.forEach((id, values) -> data.addSeries("drone " + id, values.stream().mapToDouble(Double::doubleValue)
                .toArray(), bins, min, max));
        JFreeChart chart = ChartFactory.createHistogram(s.name() + ": Δt over " + s.pairs().size() + " seeds",
                "Δt = flight time with avoidance − without (s)", "seeds", data, PlotOrientation.VERTICAL, true, false,
                false);
        XYPlot plot = chart.getXYPlot();
        plot.setForegroundAlpha(0.6f);
        plot.getRangeAxis().setStandardTickUnits(NumberAxis.createIntegerTickUnits()); // counts of seeds
        ((XYBarRenderer) plot.getRenderer()).setShadowVisible(false);
        Files.createDirectories(png.toAbsolutePath().getParent());
        Path tmp = Files.createTempFile(png.toAbsolutePath().getParent(), "." + png.getFileName(), ".tmp");
        try {
            ChartUtils.saveChartAsPNG(tmp.toFile(), chart, WIDTH, HEIGHT);
            Files.move(tmp, png, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        } finally {
            Files.deleteIfExists(tmp);
        }
    }
}
