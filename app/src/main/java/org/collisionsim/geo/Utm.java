package org.collisionsim.geo;

import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.UtmPoint;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.locationtech.proj4j.BasicCoordinateTransform;
import org.locationtech.proj4j.CRSFactory;
import org.locationtech.proj4j.CoordinateReferenceSystem;
import org.locationtech.proj4j.CoordinateTransform;
import org.locationtech.proj4j.ProjCoordinate;

/**
 * WGS84 ⇄ UTM with proj4j, for any zone and both hemispheres. A scenario fixes one zone for all its drones
 * (the zone of its first point) so distances between drones near a zone border stay meaningful.
 * Thread-safe: proj4j transforms keep scratch state, so each call builds its own coordinate objects and
 * transforms are kept per thread.
 */
public final class Utm {

    private static final CRSFactory CRS = new CRSFactory();
    private static final CoordinateReferenceSystem WGS84 =
            CRS.createFromParameters("WGS84", "+proj=longlat +datum=WGS84 +no_defs");

    /**
     * A cache of derived data, not run state: one projection per zone and hemisphere, a pure function of them,
     * shared by every run in the JVM (a projection keeps nothing of its callers; its transforms are per thread).
     */
    private static final Map<Long, Utm> CACHE = new ConcurrentHashMap<>();

    private final int zone;
    private final boolean south;
    private final ThreadLocal<CoordinateTransform> forward;
    private final ThreadLocal<CoordinateTransform> inverse;

    private Utm(int zone, boolean south) {
        this.zone = zone;
        this.south = south;
        CoordinateReferenceSystem utm = CRS.createFromParameters("UTM" + zone + (south ? "S" : "N"),
                "+proj=utm +zone=" + zone + (south ? " +south" : "") + " +datum=WGS84 +units=m +no_defs");
        this.forward = ThreadLocal.withInitial(() -> new BasicCoordinateTransform(WGS84, utm));
        this.inverse = ThreadLocal.withInitial(() -> new BasicCoordinateTransform(utm, WGS84));
    }

    /** The projection of a given zone (1..60) and hemisphere. */
    public static Utm zone(int zone, boolean south) {
        if (zone < 1 || zone > 60) {
            throw new IllegalArgumentException("UTM zone outside 1..60: " + zone);
        }
        return CACHE.computeIfAbsent(zone * 2L + (south ? 1 : 0), k -> new Utm(zone, south));
    }

    /** The projection of the zone and hemisphere that contain the given point. */
    public static Utm containing(GeoPoint p) {
        return zone(zoneOf(p.lonDeg()), p.latDeg() < 0);
    }

    /** Standard UTM zone number for a longitude (the Norway/Svalbard exceptions are not applied). */
    public static int zoneOf(double lonDeg) {
        int z = (int) Math.floor((lonDeg + 180) / 6) + 1;
        return Math.min(60, Math.max(1, z));
    }

    public int zone() {
        return zone;
    }

    public boolean south() {
        return south;
    }

    public UtmPoint toUtm(GeoPoint p) {
        ProjCoordinate out = new ProjCoordinate();
        forward.get().transform(new ProjCoordinate(p.lonDeg(), p.latDeg()), out);
        return new UtmPoint(out.x, out.y, p.altM(), zone, south);
    }

    public GeoPoint toGeo(UtmPoint u) {
        if (u.zone() != zone || u.south() != south) {
            return zone(u.zone(), u.south()).toGeo(u);
        }
        ProjCoordinate out = new ProjCoordinate();
        inverse.get().transform(new ProjCoordinate(u.eastingM(), u.northingM()), out);
        return new GeoPoint(out.y, out.x, u.altM());
    }
}
