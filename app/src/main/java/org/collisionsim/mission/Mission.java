package org.collisionsim.mission;

import java.nio.file.Path;
import java.util.List;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.geo.Geodesy;

/**
 * One drone's mission: the items to fly, in order, starting with the first waypoint (SPEC §4: the one marked
 * current, else the first). Home is not an item: it is {@link #start()}, the first waypoint on the ground.
 * The LAND that the experiment appends is not an item either.
 *
 * @param name   a label for reports (the Placemark name, or the file name)
 * @param source the file it was read from
 * @param items  the items, the first one positional
 */
public record Mission(String name, Path source, List<MissionItem> items) {

    public Mission {
        items = List.copyOf(items);
        if (items.isEmpty() || !items.get(0).isPositional()) {
            throw new IllegalArgumentException("a mission starts with a waypoint");
        }
    }

    /** The positional items (the path the drone flies), in order. */
    public List<MissionItem> waypoints() {
        return items.stream().filter(MissionItem::isPositional).toList();
    }

    /** Where the drone starts: the first waypoint's latitude and longitude, on the ground (altitude 0). */
    public GeoPoint start() {
        return items.get(0).position().withAltM(0);
    }

    /** Heading at start, degrees: toward the second waypoint, or north when there is none. */
    public double startHeadingDeg() {
        List<MissionItem> wps = waypoints();
        if (wps.size() < 2) {
            return 0;
        }
        return Geodesy.bearingDeg(wps.get(0).position(), wps.get(1).position());
    }

    /** The take-off altitude: the first waypoint's altitude (already raised to the minimum). */
    public double takeOffAltitudeM() {
        return items.get(0).altM();
    }
}
