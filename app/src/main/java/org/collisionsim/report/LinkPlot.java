package org.collisionsim.report;

import java.awt.BasicStroke;
import java.awt.Color;
import java.util.List;
import java.util.Map;
import org.collisionsim.link.LinkBench;
import org.collisionsim.link.Wifi80211a;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/** bench link's figure: delivery against distance for two drones, a line per link model beside the thesis' curve. */
public final class LinkPlot {

    private static final double MAX_M = 600;
    /** Told apart on white and in grey print; no yellow. */
    private static final Color[] PALETTE = {new Color(0xD6, 0x27, 0x28), new Color(0x1F, 0x77, 0xB4),
        new Color(0x2C, 0xA0, 0x2C), new Color(0xFF, 0x7F, 0x0E), new Color(0x94, 0x67, 0xBD)};

    private LinkPlot() {
    }

    /** {@code byLink}: each link model's spec and its points, in the order to draw them. */
    public static JFreeChart delivery(Map<String, List<LinkBench.DistancePoint>> byLink) {
        XYSeriesCollection data = new XYSeriesCollection();
        XYSeries thesis = new XYSeries("thesis' field curve 1 − p(d)");
        for (double d = 0; d <= MAX_M; d += 10) {
            thesis.add(d, 100 * (1 - Wifi80211a.lossProbability(d)));
        }
        data.addSeries(thesis);
        byLink.forEach((spec, points) -> {
            XYSeries s = new XYSeries(spec);
            points.forEach(p -> s.add(p.distanceM(), 100 * p.ratio()));
            data.addSeries(s);
        });
        JFreeChart chart = ChartFactory.createXYLineChart("Delivery against distance: two drones, 1500-byte frames "
                + "at 50 per second", "distance between the drones (m)", "frames delivered (%)", data,
                PlotOrientation.VERTICAL, true, true, false);
        XYPlot plot = chart.getXYPlot();
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(Color.LIGHT_GRAY);
        plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
        XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer(true, true);
        renderer.setSeriesShapesVisible(0, false);
        renderer.setSeriesPaint(0, Color.DARK_GRAY);
        renderer.setSeriesStroke(0, new BasicStroke(2.5f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10,
                new float[] {8, 6}, 0)); // the reference, dashed under the models
        for (int i = 1; i < data.getSeriesCount(); i++) {
            renderer.setSeriesPaint(i, PALETTE[(i - 1) % PALETTE.length]);
            // thinner for each later model, so that one lying on another (ns-3's defaults on csma:logdistance)
            // still shows
            renderer.setSeriesStroke(i, new BasicStroke(Math.max(1f, 4.5f - 1.1f * (i - 1))));
        }
        plot.setRenderer(renderer);
        return chart;
    }
}
