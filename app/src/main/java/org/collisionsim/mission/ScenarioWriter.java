package org.collisionsim.mission;

import java.io.IOException;
import java.io.Writer;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.report.AtomicFiles;

/**
 * Writes a scenario folder that {@link ScenarioLoader} reads back: {@code mission.kml} (one Google Earth path per
 * drone) and {@code speeds.txt}. Each file goes through a temporary file and a rename.
 */
public final class ScenarioWriter {

    /** KML line colours (aabbggrr), one per drone in turn, so Google Earth shows the routes apart. */
    private static final List<String> COLOURS = List.of("ff0000ff", "ffff0000", "ff00ff00", "ff00ffff", "ffff00ff",
            "ffffff00", "ff0080ff", "ff8000ff");

    /** A drone's path and speed. */
    public record DronePath(List<GeoPoint> waypoints, double speedMps, String description) {
        public DronePath {
            waypoints = List.copyOf(waypoints);
        }
    }

    public void write(Path folder, String title, String description, List<DronePath> drones) throws IOException {
        AtomicFiles.write(folder.resolve(ScenarioLoader.KML_FILE), w -> kml(w, title, description, drones));
        AtomicFiles.write(folder.resolve(ScenarioLoader.SPEEDS_FILE), w -> {
            w.write("# " + title + ": m/s, one line per drone\n");
            for (DronePath d : drones) {
                w.write(String.format(Locale.ROOT, "%.2f%n", d.speedMps()));
            }
        });
    }

    private static void kml(Writer w, String title, String description, List<DronePath> drones) throws IOException {
        w.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n"
                + "<Document>\n\t<name>" + xml(title) + "</name>\n\t<description>" + xml(description)
                + "</description>\n");
        for (int i = 0; i < drones.size(); i++) {
            w.write("\t<Style id=\"s_drone" + (i + 1) + "\"><LineStyle><color>" + COLOURS.get(i % COLOURS.size())
                    + "</color><width>3</width></LineStyle></Style>\n");
        }
        for (int i = 0; i < drones.size(); i++) {
            DronePath d = drones.get(i);
            w.write("\t<Placemark>\n\t\t<name>drone " + (i + 1) + "</name>\n\t\t<description>"
                    + xml(d.description()) + "</description>\n\t\t<styleUrl>#s_drone" + (i + 1)
                    + "</styleUrl>\n\t\t<LineString>\n\t\t\t<tessellate>1</tessellate>\n\t\t\t<coordinates>");
            for (GeoPoint p : d.waypoints()) {
                w.write(String.format(Locale.ROOT, " %.10f,%.10f,0", p.lonDeg(), p.latDeg()));
            }
            w.write(" </coordinates>\n\t\t</LineString>\n\t</Placemark>\n");
        }
        w.write("</Document>\n</kml>\n");
    }

    private static String xml(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }
}
