package org.collisionsim.report;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.xml.XMLConstants;
import javax.xml.parsers.DocumentBuilderFactory;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.InputException;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

/**
 * Reads a results folder back, as {@link ReportWriter} writes it (for the desktop's replay): summary.json with
 * every drone's track from its drone-&lt;id&gt;.csv, the missions drawn in tracks.kml and the desktop's
 * {@link ProtocolStates} when they are there. A folder
 * that is not one, or a file that does not parse, is one line naming the file (and the line).
 */
public final class ResultsReader {

    /**
     * What a results folder holds: the run with every track, per drone id its mission and its protocol states
     * (each may be empty: a folder without tracks.kml, or one `run` wrote, which has no protocol-states.csv).
     */
    public record Folder(Path dir, RunResult result, Map<Integer, List<GeoPoint>> missions,
                         Map<Integer, List<ProtocolStates.Change>> states) {

        public Folder {
            missions = Map.copyOf(missions);
            states = Map.copyOf(states);
        }
    }

    private static final List<String> COLUMNS = List.of("timeS", "lat", "lon", "relativeAltM", "utmX", "utmY",
            "groundSpeedMps", "headingDeg", "mode");
    /**
     * Written since the fidelity tool needed SITL's own clock and the disarm; older folders lack them (their rows
     * read armed and NaN).
     */
    private static final String ARMED = "armed";
    private static final String VEHICLE_TIME = "vehicleTimeS";
    private static final String MISSION = " mission";

    private final ReportWriter writer = new ReportWriter();

    public Folder read(Path dir) throws InputException {
        if (!Files.isDirectory(dir)) {
            throw new InputException(dir, "not a folder");
        }
        Path summary = dir.resolve("summary.json");
        if (!Files.isRegularFile(summary)) {
            throw new InputException(dir, "not a results folder (no summary.json; `run` and the desktop's Save "
                    + "write one)");
        }
        RunResult r;
        try {
            r = writer.read(summary);
        } catch (IOException | RuntimeException e) {
            String m = String.valueOf(e.getMessage());
            throw new InputException(summary, "not a results summary: " + m.lines().findFirst().orElse(m));
        }
        if (r.drones().isEmpty()) {
            throw new InputException(summary, "no drones in it");
        }
        List<DroneResult> drones = new ArrayList<>();
        for (DroneResult d : r.drones()) {
            List<TrackSample> track = track(dir.resolve("drone-" + d.id() + ".csv"));
            drones.add(new DroneResult(d.id(), d.speedMps(), d.flightTimeS(), d.landed(), d.waypointsReached(),
                    d.stateTimesS(), d.risksSolved(), d.emergencyLanded(), track, d.counters(), d.protocolFailure(),
                    d.mavlinkResends(), d.measures()));
        }
        RunResult withTracks = new RunResult(r.scenario(), r.backend(), r.protocol(), r.speedup(), r.seed(),
                r.outcome(), r.abortReason(), r.testDurationS(), drones, r.collisions(), r.minSeparationM(),
                r.minHorizontalSeparationM(), r.minVerticalSeparationM(), r.beacons(), r.configuration(), r.warnings(), r.pacing(),
                r.waits());
        return new Folder(dir, withTracks, missions(dir.resolve("tracks.kml")), ProtocolStates.read(dir));
    }

    /** A drone-&lt;id&gt;.csv: its columns found by the header's names, so a column added later is no harm. */
    static List<TrackSample> track(Path csv) throws InputException {
        if (!Files.isRegularFile(csv)) {
            throw new InputException(csv, "missing: every drone of summary.json has its track there");
        }
        List<TrackSample> out = new ArrayList<>();
        int[] at = new int[COLUMNS.size()];
        int[] width = new int[1];
        int[] armed = new int[1];
        int[] vehicleTime = new int[1];
        CsvRows.read(csv, names -> {
            for (int i = 0; i < at.length; i++) {
                at[i] = names.indexOf(COLUMNS.get(i));
                if (at[i] < 0) {
                    throw new InputException(csv, 1, "no column " + COLUMNS.get(i) + " in the header (expected "
                            + String.join(",", COLUMNS) + ")");
                }
            }
            width[0] = names.size();
            armed[0] = names.indexOf(ARMED);
            vehicleTime[0] = names.indexOf(VEHICLE_TIME);
        }, (lineNo, f) -> {
            if (f.length < width[0]) {
                throw new InputException(csv, lineNo, "expected " + width[0] + " values, got " + f.length);
            }
            TrackSample t = new TrackSample(num(f[at[0]]), num(f[at[1]]), num(f[at[2]]), num(f[at[3]]),
                    num(f[at[4]]), num(f[at[5]]), num(f[at[6]]), num(f[at[7]]), f[at[8]],
                    armed[0] < 0 || !"0".equals(f[armed[0]]),
                    vehicleTime[0] < 0 || f[vehicleTime[0]].isEmpty() ? Double.NaN : num(f[vehicleTime[0]]));
            if (Math.abs(t.latDeg()) > 90 || Math.abs(t.lonDeg()) > 180) {
                throw new InputException(csv, lineNo, "not a position: " + t.latDeg() + ", " + t.lonDeg());
            }
            out.add(t);
        });
        return out;
    }

    private static double num(String s) {
        double v = Double.parseDouble(s);
        if (!Double.isFinite(v)) {
            throw new NumberFormatException("'" + s + "'");
        }
        return v;
    }

    /**
     * The "drone N mission" LineStrings of tracks.kml (TracksKml writes them), by drone id; none when the file is
     * missing or unreadable: the tracks replay without their missions then.
     */
    static Map<Integer, List<GeoPoint>> missions(Path kml) {
        Map<Integer, List<GeoPoint>> out = new LinkedHashMap<>();
        if (!Files.isRegularFile(kml)) {
            return out;
        }
        try {
            DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
            f.setFeature(XMLConstants.FEATURE_SECURE_PROCESSING, true);
            f.setFeature("http://apache.org/xml/features/disallow-doctype-decl", true);
            Document doc = f.newDocumentBuilder().parse(kml.toFile());
            NodeList placemarks = doc.getElementsByTagName("Placemark");
            for (int i = 0; i < placemarks.getLength(); i++) {
                Element p = (Element) placemarks.item(i);
                String name = text(p, "name");
                NodeList coords = p.getElementsByTagName("coordinates");
                if (!name.startsWith("drone ") || !name.endsWith(MISSION) || coords.getLength() == 0) {
                    continue;
                }
                int id = Integer.parseInt(name.substring("drone ".length(), name.length() - MISSION.length()));
                List<GeoPoint> route = new ArrayList<>();
                for (String c : coords.item(0).getTextContent().strip().split("\\s+")) {
                    String[] lonLatAlt = c.split(",");
                    route.add(new GeoPoint(Double.parseDouble(lonLatAlt[1]), Double.parseDouble(lonLatAlt[0]),
                            lonLatAlt.length > 2 ? Double.parseDouble(lonLatAlt[2]) : 0));
                }
                if (!route.isEmpty()) {
                    out.put(id, route);
                }
            }
            return out;
        } catch (Exception e) {
            // a damaged tracks.kml costs the replay its mission legs only
            return new LinkedHashMap<>();
        }
    }

    private static String text(Element e, String tag) {
        NodeList n = e.getElementsByTagName(tag);
        return n.getLength() == 0 ? "" : n.item(0).getTextContent().strip();
    }
}
