package org.collisionsim.mission;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.geo.Utm;
import org.collisionsim.api.UtmPoint;

/**
 * Random encounters for swarm studies: N straight routes, each through a point of a common circular area, with
 * random headings and speeds, timed so that the drones reach their crossing points within a window of each other
 * (0: all at once). Pure and seeded: the same parameters give the same scenario.
 *
 * @param drones       how many routes
 * @param center       the centre of the common area
 * @param areaDiameterM the common area every route crosses
 * @param routeM       the length of the longest route before its crossing point (the fastest drone's)
 * @param minSpeedMps  slowest mission speed
 * @param maxSpeedMps  fastest mission speed
 * @param windowS      arrival times at the crossing points spread over this many seconds
 * @param minStartSeparationM starting points are at least this far apart, so take-offs cannot collide
 * @param seed         seed of every random choice
 */
public record RandomScenario(int drones, GeoPoint center, double areaDiameterM, double routeM, double minSpeedMps,
                             double maxSpeedMps, double windowS, double minStartSeparationM, long seed) {

    /** Starting points are drawn again at most this often before the parameters are said to be impossible. */
    private static final int MAX_TRIES = 10_000;

    public RandomScenario {
        if (drones < 1) {
            throw new IllegalArgumentException("drones must be at least 1");
        }
        if (!(areaDiameterM >= 0 && routeM > 0 && minSpeedMps > 0 && maxSpeedMps >= minSpeedMps && windowS >= 0
                && minStartSeparationM >= 0)) {
            throw new IllegalArgumentException("invalid random scenario parameters");
        }
    }

    /** One generated route: its two ends, its speed, and why it is where it is. */
    public record Route(GeoPoint start, GeoPoint end, double speedMps, double headingDeg, double arrivalS) {
    }

    /** Draws the routes; fails when the starting points cannot be kept apart (too many drones for the area). */
    public List<Route> generate() {
        SplittableRandom rng = new SplittableRandom(seed);
        Utm utm = Utm.containing(center);
        UtmPoint c = utm.toUtm(center);
        // the fastest drone needs routeM to reach its crossing point: everyone's clock starts together
        double leadS = routeM / maxSpeedMps;
        List<Route> routes = new ArrayList<>();
        List<UtmPoint> starts = new ArrayList<>();
        int tries = 0;
        while (routes.size() < drones) {
            if (++tries > MAX_TRIES) {
                throw new IllegalArgumentException(String.format(Locale.ROOT,
                        "cannot place %d starting points %.0f m apart; use a longer route or fewer drones", drones,
                        minStartSeparationM));
            }
            double r = areaDiameterM / 2 * Math.sqrt(rng.nextDouble());
            double a = rng.nextDouble(2 * Math.PI);
            double crossE = c.eastingM() + r * Math.cos(a);
            double crossN = c.northingM() + r * Math.sin(a);
            double headingDeg = rng.nextDouble(360);
            // to the centimetre per second, as speeds.txt writes it, so the file flies the timing planned here
            double speed = Math.round((minSpeedMps + rng.nextDouble() * (maxSpeedMps - minSpeedMps)) * 100) / 100.0;
            double arrivalS = leadS + rng.nextDouble() * windowS;
            double before = speed * arrivalS;
            double h = Math.toRadians(headingDeg);
            double dirE = Math.sin(h);
            double dirN = Math.cos(h);
            UtmPoint start = new UtmPoint(crossE - dirE * before, crossN - dirN * before, 0, c.zone(), c.south());
            if (starts.stream().anyMatch(s -> s.horizontalDistanceM(start) < minStartSeparationM)) {
                continue;
            }
            // as far past the crossing as before it: every route leaves the area the same way it came in
            UtmPoint end = new UtmPoint(crossE + dirE * before, crossN + dirN * before, 0, c.zone(), c.south());
            starts.add(start);
            routes.add(new Route(utm.toGeo(start), utm.toGeo(end), speed, headingDeg, arrivalS));
        }
        return routes;
    }

    /** What a scenario file says of how it was made, so it can be made again. */
    public String describe() {
        return String.format(Locale.ROOT, "scenario random --drones %d --seed %d --center %.7f,%.7f --area-m %.1f "
                        + "--route-m %.1f --speed %.1f..%.1f --window-s %.1f --min-start-separation-m %.1f",
                drones, seed, center.latDeg(), center.lonDeg(), areaDiameterM, routeM, minSpeedMps, maxSpeedMps,
                windowS, minStartSeparationM);
    }
}
