package org.collisionsim.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.awt.Stroke;
import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.awt.geom.AffineTransform;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.collisionsim.experiment.DroneSnapshot;
import org.collisionsim.experiment.FleetSnapshot;
import org.collisionsim.experiment.RunInfo;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.Overlay;
import org.collisionsim.report.CollisionRecord;
import org.collisionsim.report.RunPlots;
import org.jxmapviewer.JXMapViewer;
import org.jxmapviewer.input.PanMouseInputListener;
import org.jxmapviewer.input.ZoomMouseWheelListenerCursor;
import org.jxmapviewer.viewer.GeoPosition;
import org.jxmapviewer.viewer.TileFactoryInfo;
import org.jxmapviewer.viewer.util.GeoUtil;

/**
 * The aerial view (figs. 4–6, 9, 27): the background tiles dimmed, each drone's mission as dashed legs, its flown
 * track, its safety circle (collision distance) and, once airborne, the protocol's overlays — risk circle, the
 * band of circles around every predicted point of the beacons received, safe points — and collision marks; each
 * drone coloured by its protocol state and labelled with its id and altitude. Wheel zooms, drag pans, and there
 * are a scale bar and a north arrow. Everything is drawn in the map's own (Web Mercator) projection: positions
 * are projected once, when they arrive, to the most detailed zoom level's pixels, and a paint only scales them.
 * Event thread only.
 */
final class MapView extends JXMapViewer {

    private static final Color DIM = new Color(255, 255, 255, 110);
    private static final Stroke DASHED = new BasicStroke(1.6f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND, 1f,
            new float[] {7f, 5f}, 0f);
    private static final Stroke RISK = new BasicStroke(1.2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND, 1f,
            new float[] {4f, 4f}, 0f);
    private static final Stroke THIN = new BasicStroke(1f);
    /** Above this many predicted points on the map, or below this radius, bands are drawn as strokes. */
    private static final int MAX_CIRCLES = 600;
    private static final double MIN_CIRCLE_PX = 2;
    private static final int MAX_SMOOTH_DRONES = 20;
    private static final Stroke TRACK = new BasicStroke(2.2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND);

    /** A drone as last seen, projected. */
    private record Drawn(int id, Point2D at, String label, String state, List<Band> bands, double riskRadiusM,
                         List<Point2D> markers, List<String> markerLabels) {
    }

    /** The circles around one predicted route. */
    private record Band(int sender, List<Point2D> points, double radiusM) {
    }

    private final XyzTiles tiles;
    private final TileFactoryInfo info;
    private final int minRedrawPx;
    private RunInfo run;
    private final Map<Integer, List<Point2D>> missions = new LinkedHashMap<>();
    private final Map<Integer, Path2D.Double> tracks = new LinkedHashMap<>();
    private final Map<Integer, Point2D> lastTrackPoint = new LinkedHashMap<>();
    private final List<Point2D> collisionMarks = new ArrayList<>();
    private final Set<String> collisionsSeen = new HashSet<>();
    private List<Drawn> drones = List.of();
    /** The drones' colours by state: the protocol's, or the replay's (which knows flight modes only). */
    private Map<String, Color> legend = StateColours.LEGEND;
    private Map<Integer, Point2D> paintedAt = Map.of();
    private Map<Integer, String> paintedStates = Map.of();
    private double metresPerPixel0 = 1;
    private String caption = "";
    private boolean fitted;
    private long paints;
    private long paintNanos;
    private long paintCpuNanos;
    private final ThreadMXBean threads = ManagementFactory.getThreadMXBean();

    MapView(XyzTiles tiles, int minRedrawPx) {
        this.tiles = tiles;
        this.info = tiles.getInfo();
        this.minRedrawPx = minRedrawPx;
        setName("map");
        setTileFactory(tiles);
        setLoadingImage(XyzTiles.gridTile());
        setZoom(3);
        setAddressLocation(new GeoPosition(40.0, -3.7));
        PanMouseInputListener pan = new PanMouseInputListener(this);
        addMouseListener(pan);
        addMouseMotionListener(pan);
        addMouseWheelListener(new ZoomMouseWheelListenerCursor(this));
        setOverlayPainter((g, map, w, h) -> paintOverlay(g, w, h));
        addComponentListener(new ComponentAdapter() {
            @Override
            public void componentResized(ComponentEvent e) {
                if (!fitted && run != null && getWidth() > 0) {
                    fitAll();
                }
            }
        });
    }

    XyzTiles tiles() {
        return tiles;
    }

    /** The text in the top-left corner (phase, times). */
    void caption(String text) {
        caption = text;
        repaint();
    }

    void show(RunInfo info) {
        run = info;
        missions.clear();
        info.missions().forEach((id, route) -> missions.put(id, route.stream().map(this::project).toList()));
        GeoPoint any = info.missions().values().iterator().next().get(0);
        Point2D a = project(any);
        Point2D b = project(new GeoPoint(any.latDeg() + 0.001, any.lonDeg(), 0));
        metresPerPixel0 = 0.001 * 111_195 / a.distance(b);
        fitAll();
        repaint();
    }

    /** A new picture of the run: projects it, extends the tracks, and repaints when something moved enough. */
    void show(FleetSnapshot s) {
        List<Drawn> now = new ArrayList<>();
        Map<Integer, Point2D> positions = new LinkedHashMap<>();
        for (DroneSnapshot d : s.drones()) {
            if (!d.hasPosition()) {
                continue;
            }
            Point2D p = project(d.position());
            positions.put(d.id(), p);
            if (d.armed()) {
                extendTrack(d.id(), p);
            }
            List<Band> bands = new ArrayList<>();
            List<Point2D> markers = new ArrayList<>();
            List<String> labels = new ArrayList<>();
            double risk = 0;
            for (Overlay o : d.protocol().overlays()) {
                switch (o.kind()) {
                    case CIRCLE -> risk = o.radiusM();
                    case BAND -> bands.add(new Band(sender(o.label(), d.id()), o.points().stream()
                            .map(this::project).toList(), o.radiusM()));
                    case MARKER -> o.points().forEach(q -> {
                        markers.add(project(q));
                        labels.add(o.label());
                    });
                    case LINE -> { }
                }
            }
            now.add(new Drawn(d.id(), p, String.format(Locale.ROOT, "%d · %.0f m", d.id(), d.position().altM()),
                    d.protocol().state(), bands, risk, markers, labels));
        }
        for (CollisionRecord c : s.collisions()) {
            String key = c.droneA() + "-" + c.droneB() + "@" + c.timeS();
            Point2D a = positions.get(c.droneA());
            Point2D b = positions.get(c.droneB());
            if (a != null && b != null && collisionsSeen.add(key)) {
                collisionMarks.add(new Point2D.Double((a.getX() + b.getX()) / 2, (a.getY() + b.getY()) / 2));
            }
        }
        drones = now;
        if (movedEnough(now)) {
            repaint();
        }
    }

    /** Colours drones by these states instead of the protocol's (the replay). */
    void legend(Map<String, Color> states) {
        legend = states;
        repaint();
    }

    /** Forgets the flown tracks and the collision marks (the replay going back in time). */
    void clearTracks() {
        tracks.clear();
        lastTrackPoint.clear();
        collisionMarks.clear();
        collisionsSeen.clear();
        repaint();
    }

    /** Extends drone {@code id}'s flown track through {@code points} (the replay's samples). */
    void extendTrack(int id, List<GeoPoint> points) {
        points.forEach(p -> extendTrack(id, project(p)));
        repaint();
    }

    int collisionMarkCount() {
        return collisionMarks.size();
    }

    /** Each drone drawn now, by id: its state. */
    Map<Integer, String> drawnStates() {
        Map<Integer, String> m = new LinkedHashMap<>();
        drones.forEach(d -> m.put(d.id(), d.state()));
        return m;
    }

    /** Zooms and centres so every mission and drone shows. */
    void fitAll() {
        Set<GeoPosition> all = new HashSet<>();
        if (run != null) {
            run.missions().values().forEach(r -> r.forEach(p -> all.add(new GeoPosition(p.latDeg(), p.lonDeg()))));
        }
        for (Drawn d : drones) {
            all.add(GeoUtil.getPosition(d.at(), 0, info));
        }
        if (all.isEmpty() || getWidth() <= 0) {
            return;
        }
        fitted = true;
        zoomToBestFit(all, 0.75);
    }

    /** Zooms in on the drones and the routes they predict (the screenshot of an avoidance). */
    void focusOnDrones() {
        Set<GeoPosition> all = new HashSet<>();
        for (Drawn d : drones) {
            all.add(GeoUtil.getPosition(d.at(), 0, info));
            d.bands().forEach(b -> b.points().forEach(p -> all.add(GeoUtil.getPosition(p, 0, info))));
        }
        if (!all.isEmpty() && getWidth() > 0) {
            zoomToBestFit(all, 0.6);
        }
    }

    long paintCount() {
        return paints;
    }

    /** Wall nanoseconds the last paint of the overlay took. */
    long lastPaintNanos() {
        return paintNanos;
    }

    /** CPU nanoseconds of the event thread in the last paint of the overlay (what it costs, whatever the load). */
    long lastPaintCpuNanos() {
        return paintCpuNanos;
    }

    private boolean movedEnough(List<Drawn> now) {
        double scale = Math.pow(2, getZoom());
        boolean changed = now.size() != paintedAt.size();
        for (Drawn d : now) {
            Point2D before = paintedAt.get(d.id());
            changed |= before == null || before.distance(d.at()) / scale >= minRedrawPx
                    || !d.state().equals(paintedStates.get(d.id())) || !d.bands().isEmpty();
        }
        return changed;
    }

    private void extendTrack(int id, Point2D p) {
        Point2D last = lastTrackPoint.get(id);
        Path2D.Double path = tracks.get(id);
        if (path == null) {
            path = new Path2D.Double();
            path.moveTo(p.getX(), p.getY());
            tracks.put(id, path);
        } else if (last.distance(p) >= 1) {
            path.lineTo(p.getX(), p.getY());
        } else {
            return;
        }
        lastTrackPoint.put(id, p);
    }

    /** "predicted route of drone N as received" names its sender; a drone's own route is its own. */
    private static int sender(String label, int self) {
        String tag = "of drone ";
        int i = label.indexOf(tag);
        if (i < 0) {
            return self;
        }
        int j = i + tag.length();
        int k = j;
        while (k < label.length() && Character.isDigit(label.charAt(k))) {
            k++;
        }
        return k > j ? Integer.parseInt(label.substring(j, k)) : self;
    }

    private Point2D project(GeoPoint p) {
        return GeoUtil.getBitmapCoordinate(p.latDeg(), p.lonDeg(), 0, info);
    }

    private void paintOverlay(Graphics2D g0, int w, int h) {
        long start = System.nanoTime();
        long startCpu = threads.getCurrentThreadCpuTime();
        Graphics2D g = (Graphics2D) g0.create();
        try {
            // antialiasing costs most of a paint with many drones; they are small then anyway
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, drones.size() <= MAX_SMOOTH_DRONES
                    ? RenderingHints.VALUE_ANTIALIAS_ON : RenderingHints.VALUE_ANTIALIAS_OFF);
            g.setColor(DIM);
            g.fillRect(0, 0, w, h);
            Rectangle vp = getViewportBounds();
            double k = 1 / Math.pow(2, getZoom());
            AffineTransform toScreen = new AffineTransform(k, 0, 0, k, -vp.x, -vp.y);
            double pxPerM = k / metresPerPixel0;
            paintRoutes(g, toScreen);
            paintProtocol(g, toScreen, pxPerM);
            paintDrones(g, toScreen, pxPerM);
            paintFurniture(g, w, h, pxPerM);
            Map<Integer, Point2D> at = new LinkedHashMap<>();
            Map<Integer, String> states = new LinkedHashMap<>();
            drones.forEach(d -> {
                at.put(d.id(), d.at());
                states.put(d.id(), d.state());
            });
            paintedAt = at;
            paintedStates = states;
        } finally {
            g.dispose();
        }
        paintNanos = System.nanoTime() - start;
        paintCpuNanos = threads.getCurrentThreadCpuTime() - startCpu;
        paints++;
    }

    private void paintRoutes(Graphics2D g, AffineTransform t) {
        for (Map.Entry<Integer, List<Point2D>> e : missions.entrySet()) {
            Color c = RunPlots.droneColour(e.getKey());
            g.setColor(new Color(c.getRed(), c.getGreen(), c.getBlue(), 170));
            g.setStroke(DASHED);
            List<Point2D> route = e.getValue();
            for (int i = 1; i < route.size(); i++) {
                g.draw(new Line2D.Double(t.transform(route.get(i - 1), null), t.transform(route.get(i), null)));
            }
            for (Point2D p : route) {
                Point2D s = t.transform(p, null);
                g.fill(new Rectangle.Double(s.getX() - 2.5, s.getY() - 2.5, 5, 5));
            }
        }
        g.setStroke(TRACK);
        for (Map.Entry<Integer, Path2D.Double> e : tracks.entrySet()) {
            g.setColor(RunPlots.droneColour(e.getKey()));
            g.draw(t.createTransformedShape(e.getValue()));
        }
    }

    private void paintProtocol(Graphics2D g, AffineTransform t, double pxPerM) {
        // one band per sender: the route as a drone actually received it (its own when nobody heard it)
        Map<Integer, Band> bySender = new LinkedHashMap<>();
        for (Drawn d : drones) {
            for (Band b : d.bands()) {
                if (b.sender() != d.id() || !bySender.containsKey(b.sender())) {
                    bySender.put(b.sender(), b);
                }
            }
        }
        int circles = bySender.values().stream().mapToInt(b -> b.points().size()).sum();
        for (Band b : bySender.values()) {
            Color c = RunPlots.droneColour(b.sender());
            Color fill = new Color(c.getRed(), c.getGreen(), c.getBlue(), 40);
            Color line = new Color(c.getRed(), c.getGreen(), c.getBlue(), 120);
            double r = b.radiusM() * pxPerM;
            if (circles <= MAX_CIRCLES && r >= MIN_CIRCLE_PX) {
                g.setStroke(THIN);
                for (Point2D p : b.points()) {
                    Point2D s = t.transform(p, null);
                    Ellipse2D circle = new Ellipse2D.Double(s.getX() - r, s.getY() - r, 2 * r, 2 * r);
                    g.setColor(fill);
                    g.fill(circle);
                    g.setColor(line);
                    g.draw(circle);
                }
            } else {
                // many drones or far out: the band as one stroke as wide as the circles, far cheaper to paint
                Path2D.Double path = new Path2D.Double();
                for (Point2D p : b.points()) {
                    Point2D s = t.transform(p, null);
                    if (path.getCurrentPoint() == null) {
                        path.moveTo(s.getX(), s.getY());
                    } else {
                        path.lineTo(s.getX(), s.getY());
                    }
                }
                g.setColor(fill);
                g.setStroke(new BasicStroke((float) Math.max(3, 2 * r), BasicStroke.CAP_ROUND,
                        BasicStroke.JOIN_ROUND));
                g.draw(path);
            }
        }
        for (Drawn d : drones) {
            for (int i = 0; i < d.markers().size(); i++) {
                Point2D s = t.transform(d.markers().get(i), null);
                g.setColor(new Color(0x1565C0));
                g.setStroke(new BasicStroke(2f));
                g.draw(new Line2D.Double(s.getX() - 6, s.getY() - 6, s.getX() + 6, s.getY() + 6));
                g.draw(new Line2D.Double(s.getX() - 6, s.getY() + 6, s.getX() + 6, s.getY() - 6));
                g.setFont(g.getFont().deriveFont(10f));
                g.drawString(d.markerLabels().get(i) + " " + d.id(), (float) s.getX() + 8, (float) s.getY() + 4);
            }
        }
        g.setStroke(new BasicStroke(3f));
        for (Point2D p : collisionMarks) {
            Point2D s = t.transform(p, null);
            g.setColor(new Color(0xD50000));
            g.draw(new Ellipse2D.Double(s.getX() - 12, s.getY() - 12, 24, 24));
            g.draw(new Line2D.Double(s.getX() - 8, s.getY() - 8, s.getX() + 8, s.getY() + 8));
            g.draw(new Line2D.Double(s.getX() - 8, s.getY() + 8, s.getX() + 8, s.getY() - 8));
        }
    }

    private void paintDrones(Graphics2D g, AffineTransform t, double pxPerM) {
        double safety = run == null ? 0 : run.collisionDistanceM() * pxPerM;
        Font label = g.getFont().deriveFont(Font.BOLD, 11f);
        for (Drawn d : drones) {
            Point2D s = t.transform(d.at(), null);
            double x = s.getX();
            double y = s.getY();
            Color state = legend.getOrDefault(d.state(), StateColours.of(d.state()));
            g.setStroke(new BasicStroke(1.5f));
            g.setColor(new Color(0, 0, 0, 160));
            g.draw(new Ellipse2D.Double(x - safety, y - safety, 2 * safety, 2 * safety));
            if (d.riskRadiusM() > 0) {
                double r = d.riskRadiusM() * pxPerM;
                g.setStroke(RISK);
                g.setColor(state.darker());
                g.draw(new Ellipse2D.Double(x - r, y - r, 2 * r, 2 * r));
            }
            g.setColor(state);
            g.fill(new Ellipse2D.Double(x - 6, y - 6, 12, 12));
            g.setStroke(THIN);
            g.setColor(Color.BLACK);
            g.draw(new Ellipse2D.Double(x - 6, y - 6, 12, 12));
            g.setFont(label);
            String text = d.label();
            g.setColor(new Color(255, 255, 255, 200));
            FontMetrics fm = g.getFontMetrics();
            g.fillRect((int) x + 9, (int) y - 16, fm.stringWidth(text) + 4, fm.getHeight());
            g.setColor(Color.BLACK);
            g.drawString(text, (float) x + 11, (float) y - 16 + fm.getAscent());
        }
    }

    /** Scale bar, north arrow, legend, caption and the tiles' attribution. */
    private void paintFurniture(Graphics2D g, int w, int h, double pxPerM) {
        g.setFont(g.getFont().deriveFont(Font.PLAIN, 11f));
        FontMetrics fm = g.getFontMetrics();
        double metres = niceLength(120 / pxPerM);
        int bar = (int) Math.round(metres * pxPerM);
        int x0 = 14;
        int y0 = h - 24;
        g.setColor(new Color(255, 255, 255, 210));
        g.fillRect(x0 - 6, y0 - 18, bar + 60, 30);
        g.setColor(Color.BLACK);
        g.setStroke(new BasicStroke(2f));
        g.drawLine(x0, y0, x0 + bar, y0);
        g.drawLine(x0, y0 - 5, x0, y0 + 5);
        g.drawLine(x0 + bar, y0 - 5, x0 + bar, y0 + 5);
        g.drawString(metres >= 1000 ? String.format(Locale.ROOT, "%.0f km", metres / 1000)
                : String.format(Locale.ROOT, "%.0f m", metres), x0 + bar / 2f - 12, y0 - 6);

        int nx = w - 30;
        int ny = 34;
        Path2D.Double arrow = new Path2D.Double();
        arrow.moveTo(nx, ny - 20);
        arrow.lineTo(nx + 8, ny + 4);
        arrow.lineTo(nx, ny - 2);
        arrow.lineTo(nx - 8, ny + 4);
        arrow.closePath();
        g.setColor(new Color(255, 255, 255, 210));
        g.fillOval(nx - 18, ny - 26, 36, 44);
        g.setColor(Color.BLACK);
        g.fill(arrow);
        g.drawString("N", nx - fm.stringWidth("N") / 2f, ny + 16);

        int ly = 10;
        List<String> lines = new ArrayList<>();
        if (!caption.isEmpty()) {
            lines.add(caption);
        }
        if (tiles.serverDown()) {
            lines.add("background: plain grid (no tiles)");
        }
        for (String line : lines) {
            g.setColor(new Color(255, 255, 255, 210));
            g.fillRect(8, ly, fm.stringWidth(line) + 8, fm.getHeight());
            g.setColor(Color.BLACK);
            g.drawString(line, 12, ly + fm.getAscent());
            ly += fm.getHeight() + 2;
        }
        int lx = 8;
        ly += 4;
        for (Map.Entry<String, Color> e : legend.entrySet()) {
            g.setColor(new Color(255, 255, 255, 210));
            g.fillRect(lx, ly, fm.stringWidth(e.getKey()) + 24, fm.getHeight());
            g.setColor(e.getValue());
            g.fillOval(lx + 3, ly + 2, fm.getHeight() - 4, fm.getHeight() - 4);
            g.setColor(Color.BLACK);
            g.drawString(e.getKey(), lx + fm.getHeight() + 2, ly + fm.getAscent());
            ly += fm.getHeight();
        }

        String attribution = tiles.attribution();
        int aw = fm.stringWidth(attribution) + 8;
        g.setColor(new Color(255, 255, 255, 220));
        g.fillRect(w - aw, h - fm.getHeight(), aw, fm.getHeight());
        g.setColor(Color.DARK_GRAY);
        g.drawString(attribution, w - aw + 4, h - fm.getDescent());
    }

    /** 1, 2 or 5 times a power of ten, at most {@code m}. */
    static double niceLength(double m) {
        double p = Math.pow(10, Math.floor(Math.log10(m)));
        for (double f : new double[] {5, 2, 1}) {
            if (f * p <= m) {
                return f * p;
            }
        }
        return p;
    }
}
