package org.collisionsim.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.net.MalformedURLException;
import java.net.URI;
import java.net.URL;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicLong;
import java.util.logging.Level;
import java.util.logging.Logger;
import java.util.stream.Stream;
import org.jxmapviewer.cache.FileBasedLocalCache;
import org.jxmapviewer.viewer.DefaultTileFactory;
import org.jxmapviewer.viewer.Tile;
import org.jxmapviewer.viewer.TileFactoryInfo;

/**
 * The background map: tiles of an XYZ server ({@code https://host/{z}/{x}/{y}.png}, OpenStreetMap's convention)
 * through JXMapViewer2's tile factory, kept in a disk cache. A tile not (yet) loaded shows {@link #gridTile()}, a
 * plain grid, so with no network the map is a grid at once. Once a tile fails to load, the server is left alone
 * for {@link #RETRY_AFTER_MS} (the library would otherwise retry on every repaint); cached tiles still show.
 */
final class XyzTiles extends DefaultTileFactory {

    static final int TILE_PX = 256;
    static final int MAX_ZOOM = 19;
    static final long RETRY_AFTER_MS = 30_000;

    // JXMapViewer logs each failed tile with a stack trace through java.util.logging; held so it stays quiet.
    private final Logger libraryLog = Logger.getLogger("org.jxmapviewer");
    private final AtomicLong downUntilMs = new AtomicLong();
    private final AtomicLong failures = new AtomicLong();
    private final FileBasedLocalCache diskCache;
    private final Set<String> onDisk = ConcurrentHashMap.newKeySet();

    private XyzTiles(Info info, Path cacheDir) {
        super(info);
        libraryLog.setLevel(Level.OFF);
        setThreadPoolSize(2);
        setUserAgent("CollisionSimulator/0.1 (research simulator; desktop)");
        diskCache = new FileBasedLocalCache(cacheDir.toFile(), false) {
            @Override
            public void put(URL url, InputStream data) throws IOException {
                super.put(url, data);
                onDisk.add(getLocalFile(url).getPath());
            }
        };
        setLocalCache(diskCache);
        // what the disk cache holds, listed once off the event thread: a paint never asks the file system
        Thread index = new Thread(() -> {
            try (Stream<Path> files = Files.walk(cacheDir)) {
                files.filter(Files::isRegularFile).forEach(f -> onDisk.add(f.toFile().getPath()));
            } catch (IOException | UncheckedIOException e) {
                // no cache yet: nothing on disk
            }
        }, "tile-cache-index");
        index.setDaemon(true);
        index.start();
    }

    /** Tiles from {@code template}, or only the grid when it is blank. */
    static XyzTiles create(String template, Path cacheDir) {
        XyzTiles t = new XyzTiles(new Info(template.strip()), cacheDir);
        if (template.isBlank()) {
            t.downUntilMs.set(Long.MAX_VALUE);
        }
        return t;
    }

    /** The attribution the tile server asks for. */
    String attribution() {
        String url = ((Info) getInfo()).template;
        if (url.isBlank()) {
            return "no background tiles";
        }
        if (url.contains("openstreetmap.org")) {
            return "© OpenStreetMap contributors";
        }
        try {
            return "tiles: " + URI.create(url.replace("{", "").replace("}", "")).getHost();
        } catch (IllegalArgumentException e) {
            return "tiles: " + url;
        }
    }

    /** Whether the grid stands in for the server now (no network, a failing server, no template). */
    boolean serverDown() {
        return System.currentTimeMillis() < downUntilMs.get();
    }

    long failures() {
        return failures.get();
    }

    @Override
    public Tile getTile(int x, int y, int zoom) {
        if (serverDown()) {
            Tile cached = cachedOrNull(x, y, zoom);
            return cached != null ? cached : new Tile(x, y, zoom);
        }
        Tile t = super.getTile(x, y, zoom);
        if (t.loadingFailed()) {
            failures.incrementAndGet();
            downUntilMs.set(System.currentTimeMillis() + RETRY_AFTER_MS);
        }
        return t;
    }

    /** The tile when the disk cache holds it (then it loads from disk, not the server), else null. */
    private Tile cachedOrNull(int x, int y, int zoom) {
        try {
            if (onDisk.contains(diskCache.getLocalFile(new URL(getInfo().getTileUrl(x, y, zoom))).getPath())) {
                return super.getTile(x, y, zoom);
            }
        } catch (MalformedURLException e) {
            // no server at all: the grid
        }
        return null;
    }

    /** The plain grid a missing tile shows: light lines every quarter tile. */
    static BufferedImage gridTile() {
        BufferedImage img = new BufferedImage(TILE_PX, TILE_PX, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setColor(new Color(0xF2F2EE));
        g.fillRect(0, 0, TILE_PX, TILE_PX);
        g.setColor(new Color(0xDADAD2));
        g.setStroke(new BasicStroke(1f));
        for (int i = 0; i < TILE_PX; i += TILE_PX / 4) {
            g.drawLine(i, 0, i, TILE_PX);
            g.drawLine(0, i, TILE_PX, i);
        }
        g.dispose();
        return img;
    }

    /** OpenStreetMap's tiling (256 px, y from the top) with the server's URL from a template. */
    static final class Info extends TileFactoryInfo {
        private final String template;

        Info(String template) {
            super("xyz", 0, MAX_ZOOM - 1, MAX_ZOOM, TILE_PX, true, true, template, "x", "y", "z");
            this.template = template;
        }

        @Override
        public String getTileUrl(int x, int y, int zoom) {
            // JXMapViewer counts zoom from the most detailed level; XYZ servers from the whole world
            int z = MAX_ZOOM - zoom;
            return template.replace("{z}", Integer.toString(z)).replace("{x}", Integer.toString(x))
                    .replace("{y}", Integer.toString(y));
        }
    }
}
