package org.collisionsim.mission;

import java.nio.file.Path;
import java.util.Locale;
import java.util.Optional;

/** The mission file formats, told apart by file extension. */
public enum MissionFormat {
    /** Google Earth KML: one mission per Placemark with a LineString. */
    KML(".kml"),
    /** QGroundControl / Mission Planner waypoint file, {@code QGC WPL 110}: one mission. */
    QGC_WPL(".waypoints"),
    /** QGroundControl plan (JSON): one mission. */
    QGC_PLAN(".plan");

    private final String extension;

    MissionFormat(String extension) {
        this.extension = extension;
    }

    public String extension() {
        return extension;
    }

    /** The format of a file by its extension (case-insensitive), or empty when it is not a mission file. */
    public static Optional<MissionFormat> of(Path file) {
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        for (MissionFormat f : values()) {
            if (name.endsWith(f.extension)) {
                return Optional.of(f);
            }
        }
        return Optional.empty();
    }
}
