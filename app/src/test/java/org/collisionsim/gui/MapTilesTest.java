package org.collisionsim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import com.sun.net.httpserver.HttpServer;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.IntPredicate;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import org.assertj.swing.edt.GuiActionRunner;
import org.collisionsim.experiment.RunInfo;
import org.collisionsim.api.GeoPoint;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.Isolated;

/**
 * The background map against a tile server of the test's own (the JDK's HttpServer on loopback): tiles are
 * fetched and cached on disk, a second start uses the cache with the server gone, and with no server at all the
 * plain grid shows at once while the event thread stays responsive.
 */
@Isolated("it measures the event thread: nothing else of the suite runs meanwhile")
class MapTilesTest {

    /** The server's tiles: pure blue, far from the grid's near-white even dimmed. */
    private static final Color TILE = new Color(0, 0, 255);

    @TempDir
    Path temp;

    private final AtomicInteger requests = new AtomicInteger();
    private HttpServer server;
    private JFrame frame;

    @BeforeEach
    void display() {
        GuiHarness.assumeDisplay();
    }

    @AfterEach
    void close() throws Exception {
        if (server != null) {
            server.stop(0);
        }
        if (frame != null) {
            SwingUtilities.invokeAndWait(frame::dispose);
        }
    }

    @Test
    void tilesAreFetchedCachedAndServedFromTheCacheOnTheNextStart() throws Exception {
        byte[] png = png(TILE);
        server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        server.createContext("/", exchange -> {
            requests.incrementAndGet();
            exchange.getResponseHeaders().add("Content-Type", "image/png");
            exchange.sendResponseHeaders(200, png.length);
            try (OutputStream out = exchange.getResponseBody()) {
                out.write(png);
            }
        });
        server.start();
        String template = "http://127.0.0.1:" + server.getAddress().getPort() + "/{z}/{x}/{y}.png";
        Path cache = temp.resolve("cache");

        MapView first = open(template, cache);
        GuiHarness.await("tiles from the server on the map", Duration.ofSeconds(20), () -> showsTiles(first));
        assertThat(requests.get()).isPositive();
        assertThat(cachedFiles(cache)).isPositive();
        assertThat(GuiActionRunner.execute(() -> first.tiles().serverDown())).isFalse();
        SwingUtilities.invokeAndWait(frame::dispose);

        server.stop(0);
        server = null;
        int before = requests.get();
        MapView second = open(template, cache);
        GuiHarness.await("tiles from the disk cache", Duration.ofSeconds(20), () -> showsTiles(second));
        assertThat(requests.get()).isEqualTo(before);
    }

    @Test
    void withTheServerDownTheGridShowsAtOnceAndTheEventThreadStaysResponsive() throws Exception {
        // a port that was just free: nothing listens there
        int port;
        try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            port = s.getLocalPort();
        }
        MapView map = open("http://127.0.0.1:" + port + "/{z}/{x}/{y}.png", temp.resolve("cache"));
        assertThat(showsTiles(map)).isFalse();
        assertThat(grid(map)).as("the plain grid on the first paint").isTrue();

        GuiHarness.await("the server to be taken as down", Duration.ofSeconds(20),
                () -> GuiActionRunner.execute(() -> map.tiles().serverDown()));
        // the first paint on screen sets up fonts and compiles the painting: not what is measured
        for (int i = 0; i < 3; i++) {
            SwingUtilities.invokeAndWait(() -> map.paintImmediately(0, 0, map.getWidth(), map.getHeight()));
        }
        // while the map repaints (and its tiles fail), a probe posted to the event thread runs at once; the best of
        // three windows, so another process hogging this shared machine for a moment does not count as a freeze
        double bestWorstMs = Double.MAX_VALUE;
        for (int window = 0; window < 3 && bestWorstMs >= 100; window++) {
            bestWorstMs = Math.min(bestWorstMs, worstProbeMs(map, Duration.ofSeconds(2)));
        }
        assertThat(grid(map)).isTrue();
        assertThat(bestWorstMs).as("worst delay of a probe on the event thread, ms").isLessThan(100);
    }

    private static double worstProbeMs(MapView map, Duration window) throws Exception {
        AtomicLong worstNanos = new AtomicLong();
        long end = System.nanoTime() + window.toNanos();
        while (System.nanoTime() < end) {
            map.repaint();
            long posted = System.nanoTime();
            SwingUtilities.invokeLater(() -> worstNanos.accumulateAndGet(System.nanoTime() - posted, Math::max));
            Thread.sleep(20);
        }
        SwingUtilities.invokeAndWait(() -> { });
        return worstNanos.get() / 1e6;
    }

    private MapView open(String template, Path cache) throws Exception {
        return GuiActionRunner.execute(() -> {
            MapView map = new MapView(XyzTiles.create(template, cache), 1);
            frame = new JFrame("map");
            frame.add(map);
            frame.setSize(640, 480);
            frame.setVisible(true);
            map.show(new RunInfo("test", "emulated", "none", Map.of(1, List.of(new GeoPoint(39.48, -0.35, 0),
                    new GeoPoint(39.485, -0.345, 10))), Map.of(1, 5.0), 5, Map.of()));
            return map;
        });
    }

    /** Paints the map into an image and counts its pixels of the given kind. */
    private static long count(MapView map, IntPredicate pixel) {
        BufferedImage img = GuiActionRunner.execute(() -> {
            BufferedImage i = new BufferedImage(map.getWidth(), map.getHeight(), BufferedImage.TYPE_INT_RGB);
            Graphics2D g = i.createGraphics();
            map.paint(g);
            g.dispose();
            return i;
        });
        long n = 0;
        for (int y = 0; y < img.getHeight(); y += 2) {
            for (int x = 0; x < img.getWidth(); x += 2) {
                if (pixel.test(img.getRGB(x, y))) {
                    n++;
                }
            }
        }
        return n;
    }

    /** Most of the map is the server's blue (dimmed). */
    private static boolean showsTiles(MapView map) {
        long blue = count(map, rgb -> ((rgb >> 16) & 0xFF) < 160 && (rgb & 0xFF) > 200);
        return blue > (long) map.getWidth() * map.getHeight() / 4 / 2;
    }

    /** Most of the map is the grid's near-white, and none of it blue. */
    private static boolean grid(MapView map) {
        long light = count(map, rgb -> ((rgb >> 16) & 0xFF) > 220 && ((rgb >> 8) & 0xFF) > 220);
        return light > (long) map.getWidth() * map.getHeight() / 4 / 2 && !showsTiles(map);
    }

    private static long cachedFiles(Path cache) throws IOException {
        try (Stream<Path> s = Files.walk(cache)) {
            return s.filter(Files::isRegularFile).count();
        }
    }

    private static byte[] png(Color c) throws IOException {
        BufferedImage img = new BufferedImage(256, 256, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setColor(c);
        g.fillRect(0, 0, 256, 256);
        g.dispose();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ImageIO.write(img, "png", out);
        return out.toByteArray();
    }
}
