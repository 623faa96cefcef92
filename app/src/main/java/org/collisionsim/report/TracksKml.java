package org.collisionsim.report;

import java.awt.Color;
import java.io.IOException;
import java.io.Writer;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.collisionsim.api.GeoPoint;

/**
 * tracks.kml: every drone's flown track as a LineString in its colour, beside its mission (thinner, paler), for
 * Google Earth, where the researchers draw their missions. Altitudes are relative to the ground, as flown.
 */
public final class TracksKml {

    public static final String FILE = "tracks.kml";

    /** @param missions per drone id, its uploaded mission's positions (may lack a drone: no mission drawn) */
    public void write(RunResult r, Map<Integer, List<GeoPoint>> missions, Path outDir) throws IOException {
        AtomicFiles.write(outDir.resolve(FILE), w -> {
            w.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
            w.write("<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n");
            w.write("  <name>" + xml(r.scenario() + " — protocol " + r.protocol() + ", " + r.outcome())
                    + "</name>\n");
            for (DroneResult d : r.drones()) {
                Color c = RunPlots.droneColour(d.id());
                style(w, "track-" + d.id(), c, 255, 3);
                style(w, "mission-" + d.id(), c, 110, 1.5);
            }
            for (DroneResult d : r.drones()) {
                List<GeoPoint> mission = missions.get(d.id());
                if (mission != null && !mission.isEmpty()) {
                    lineString(w, "drone " + d.id() + " mission", "mission-" + d.id(), mission);
                }
                lineString(w, "drone " + d.id() + " flown", "track-" + d.id(), d.track().stream()
                        .map(t -> new GeoPoint(t.latDeg(), t.lonDeg(), t.relativeAltM())).toList());
            }
            w.write("</Document>\n</kml>\n");
        });
    }

    private static void style(Writer w, String id, Color c, int alpha, double widthPx) throws IOException {
        // KML colours are aabbggrr
        w.write(String.format(Locale.ROOT, "  <Style id=\"%s\"><LineStyle><color>%02x%02x%02x%02x</color>"
                + "<width>%.1f</width></LineStyle></Style>%n", id, alpha, c.getBlue(), c.getGreen(), c.getRed(),
                widthPx));
    }

    private static void lineString(Writer w, String name, String style, List<GeoPoint> points) throws IOException {
        w.write("  <Placemark><name>" + xml(name) + "</name><styleUrl>#" + style + "</styleUrl>\n");
        w.write("    <LineString><tessellate>1</tessellate><altitudeMode>relativeToGround</altitudeMode>"
                + "<coordinates>\n");
        StringBuilder line = new StringBuilder(48);
        for (GeoPoint p : points) {
            line.setLength(0);
            FixedPoint.append(line.append("      "), p.lonDeg(), 8).append(',');
            FixedPoint.append(line, p.latDeg(), 8).append(',');
            FixedPoint.append(line, p.altM(), 2).append('\n');
            w.append(line);
        }
        w.write("    </coordinates></LineString></Placemark>\n");
    }

    private static String xml(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }
}
