package org.collisionsim.mission;

import org.collisionsim.api.InputException;
import org.collisionsim.api.TextFiles;
import java.io.IOException;
import java.io.Reader;
import java.io.StringReader;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.xml.stream.Location;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import org.collisionsim.api.GeoPoint;

/**
 * Reads Google Earth KML (SPEC §4): every {@code Placemark} holding a {@code LineString}, in document order and
 * at any depth of {@code Document}/{@code Folder}, is one drone's mission. Other placemarks (pins, polygons),
 * styles and {@code gx:} extension elements are skipped. Elements are matched by local name, so KML 2.0–2.2
 * namespaces and a missing namespace all read the same.
 *
 * <p>KML altitudes are ignored: Google Earth paths carry no usable flight altitude, so every waypoint flies at
 * the minimum flight altitude. A mission is named after its Placemark, or {@code <file>#n} (n counts the
 * file's missions from 1) when the Placemark has no name.
 *
 * <p>A Placemark with several LineStrings (a MultiGeometry) is refused rather than guessed at.
 */
public final class KmlReader implements MissionReader {

    private static final String GX_NS = "http://www.google.com/kml/ext/2.2";

    @Override
    public List<Mission> read(Path file, double minAltitudeM) throws InputException {
        String text = TextFiles.readText(file); // KML is UTF-8 (OGC KML 2.2), whatever a prolog says
        try (Reader in = new StringReader(text)) {
            XMLStreamReader xml = newFactory().createXMLStreamReader(in);
            try {
                return new Parse(file, xml, minAltitudeM).run();
            } finally {
                xml.close();
            }
        } catch (XMLStreamException e) {
            Location at = e.getLocation();
            throw new InputException(file, at == null ? 0 : Math.max(0, at.getLineNumber()),
                    "malformed XML: " + parserMessage(e));
        } catch (IOException e) {
            throw new InputException(file, "cannot be read: " + e.getMessage());
        }
    }

    private static XMLInputFactory newFactory() {
        XMLInputFactory f = XMLInputFactory.newFactory();
        f.setProperty(XMLInputFactory.IS_NAMESPACE_AWARE, true);
        f.setProperty(XMLInputFactory.IS_COALESCING, true);
        // No DTDs and no external entities: a mission file must not make us read other files or the network.
        f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        f.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
        return f;
    }

    /** The JDK parser's message without its "ParseError at [row,col]" preamble, on one line. */
    private static String parserMessage(XMLStreamException e) {
        String m = String.valueOf(e.getMessage());
        int i = m.indexOf("Message: ");
        if (i >= 0) {
            m = m.substring(i + "Message: ".length());
        }
        return m.replaceAll("\\s+", " ").trim();
    }

    /** One pass over one file; holds the position in the element tree. */
    private static final class Parse {
        private final Path file;
        private final XMLStreamReader xml;
        private final double altM;
        private final List<Mission> missions = new ArrayList<>();

        private int depth;
        private int placemarkDepth = -1;
        private int placemarkLineStrings;
        private String placemarkName;
        private int lineStringDepth = -1;
        private int lineStringLine;
        private final List<MissionItem> waypoints = new ArrayList<>();
        private int itemsInFile;

        Parse(Path file, XMLStreamReader xml, double altM) {
            this.file = file;
            this.xml = xml;
            this.altM = altM;
        }

        List<Mission> run() throws XMLStreamException, InputException {
            while (xml.hasNext()) {
                int event = next();
                if (event == XMLStreamConstants.DTD) {
                    // KML has no DTD; refusing one outright also refuses entity-expansion bombs (billion laughs).
                    throw new InputException(file, line(), "a DOCTYPE is not allowed in KML");
                }
                if (event == XMLStreamConstants.START_ELEMENT) {
                    depth++;
                    start(xml.getLocalName(), GX_NS.equals(xml.getNamespaceURI()));
                } else if (event == XMLStreamConstants.END_ELEMENT) {
                    end();
                    depth--;
                }
            }
            if (missions.isEmpty()) {
                throw new InputException(file, "no Placemark with a LineString: nothing to fly");
            }
            return missions;
        }

        /*
         * The JDK's parser can fail on hostile bytes with a RuntimeException of its own (fuzzing found
         * MissingResourceException for bad characters in a skipped DTD): that too is malformed XML, not a crash.
         */
        private int next() throws XMLStreamException, InputException {
            try {
                return xml.next();
            } catch (RuntimeException e) {
                throw malformed(e);
            }
        }

        private String elementText() throws XMLStreamException, InputException {
            try {
                return xml.getElementText();
            } catch (RuntimeException e) {
                throw malformed(e);
            }
        }

        private InputException malformed(RuntimeException e) {
            int line;
            try {
                line = line();
            } catch (RuntimeException unknown) {
                line = 0;
            }
            return new InputException(file, line, "malformed XML (" + e.getClass().getSimpleName() + ")");
        }

        private int line() {
            return Math.max(0, xml.getLocation().getLineNumber());
        }

        private void start(String name, boolean gx) throws XMLStreamException, InputException {
            if (gx) {
                return;
            }
            if (name.equals("Placemark") && placemarkDepth < 0) {
                placemarkDepth = depth;
                placemarkName = null;
                placemarkLineStrings = 0;
            } else if (name.equals("name") && placemarkDepth >= 0 && depth == placemarkDepth + 1) {
                placemarkName = elementText().trim();
                depth--; // getElementText consumed the end tag
            } else if (name.equals("LineString") && placemarkDepth >= 0) {
                if (++placemarkLineStrings > 1) {
                    throw new InputException(file, line(),
                            "a Placemark with more than one LineString: one mission per Placemark");
                }
                lineStringDepth = depth;
                lineStringLine = line();
            } else if (name.equals("coordinates") && lineStringDepth >= 0 && depth == lineStringDepth + 1) {
                // The location after a start tag is where its text begins.
                int textLine = line();
                parseCoordinates(elementText(), textLine);
                depth--;
            }
        }

        private void end() throws InputException {
            if (depth == lineStringDepth) {
                if (waypoints.isEmpty()) {
                    throw new InputException(file, lineStringLine, "a LineString with no coordinates (empty mission)");
                }
                lineStringDepth = -1;
            } else if (depth == placemarkDepth) {
                if (placemarkLineStrings > 0) {
                    String name = placemarkName == null || placemarkName.isEmpty()
                            ? file.getFileName() + "#" + (missions.size() + 1) : placemarkName;
                    missions.add(new Mission(name, file, waypoints));
                    waypoints.clear();
                }
                placemarkDepth = -1;
            }
        }

        /** Whitespace-separated {@code lon,lat[,alt]} tuples, possibly over several lines. */
        private void parseCoordinates(String text, int firstLine) throws InputException {
            int line = firstLine;
            int i = 0;
            int n = text.length();
            while (i < n) {
                char c = text.charAt(i);
                if (Character.isWhitespace(c)) {
                    if (c == '\n') {
                        line++;
                    }
                    i++;
                    continue;
                }
                int endOfTuple = i;
                while (endOfTuple < n && !Character.isWhitespace(text.charAt(endOfTuple))) {
                    endOfTuple++;
                }
                waypoints.add(waypoint(text.substring(i, endOfTuple), line));
                itemsInFile++;
                InputFiles.checkItemCount(file, line, itemsInFile);
                i = endOfTuple;
            }
        }

        private MissionItem waypoint(String tuple, int line) throws InputException {
            String[] parts = tuple.split(",", -1);
            if (parts.length < 2 || parts.length > 3) {
                throw new InputException(file, line, "coordinate '" + tuple + "' is not lon,lat[,alt]");
            }
            double lon = InputFiles.parseNumber(file, line, "longitude", parts[0]);
            double lat = InputFiles.parseNumber(file, line, "latitude", parts[1]);
            if (parts.length == 3) {
                InputFiles.parseNumber(file, line, "altitude", parts[2]); // checked, then ignored (SPEC §4)
            }
            InputFiles.checkLatLon(file, line, lat, lon);
            return MissionItem.waypoint(new GeoPoint(lat, lon, altM));
        }
    }
}
