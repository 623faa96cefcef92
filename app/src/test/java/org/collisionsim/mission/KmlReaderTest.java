package org.collisionsim.mission;

import org.collisionsim.api.InputException;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.tuple;
import static org.collisionsim.mission.InputAssertions.assertInputError;
import static org.collisionsim.mission.InputAssertions.write;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class KmlReaderTest {

    private static final String HEAD = """
            <?xml version="1.0" encoding="UTF-8"?>
            <kml xmlns="http://www.opengis.net/kml/2.2" xmlns:gx="http://www.google.com/kml/ext/2.2">
            <Document>
            """;
    private static final String TAIL = "</Document>\n</kml>\n";

    @TempDir
    Path dir;

    private final KmlReader reader = new KmlReader();

    private Path kml(String body) {
        return write(dir, "m.kml", HEAD + body + TAIL);
    }

    @Test
    void readsEveryLineStringPlacemarkInDocumentOrderThroughNestingStylesAndGxElements() throws Exception {
        Path f = kml("""
                <name>battery</name>
                <gx:Tour><name>tour</name><gx:Playlist><gx:Wait><gx:duration>1</gx:duration></gx:Wait></gx:Playlist></gx:Tour>
                <Style id="s"><LineStyle><color>ff0000ff</color></LineStyle></Style>
                <StyleMap id="m"><Pair><key>normal</key><styleUrl>#s</styleUrl></Pair></StyleMap>
                <Folder><name>outer</name>
                  <Placemark><name>pin</name><Point><coordinates>1,2,0</coordinates></Point></Placemark>
                  <Folder><name>inner</name>
                    <Document><name>deep</name>
                      <Placemark>
                        <name>alpha</name>
                        <styleUrl>#m</styleUrl>
                        <gx:balloonVisibility>1</gx:balloonVisibility>
                        <LineString>
                          <tessellate>1</tessellate>
                          <gx:altitudeMode>relativeToSeaFloor</gx:altitudeMode>
                          <coordinates>-0.35,39.48,120 -0.34,39.47,0</coordinates>
                        </LineString>
                      </Placemark>
                    </Document>
                  </Folder>
                  <Placemark><name>area</name><Polygon><outerBoundaryIs><LinearRing>
                    <coordinates>0,0,0 1,0,0 1,1,0 0,0,0</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark>
                </Folder>
                <Placemark><name>track</name><gx:Track><gx:coord>1 2 3</gx:coord></gx:Track></Placemark>
                <Placemark>
                  <LineString><coordinates>
                      -3.66,38.97
                      -3.65,38.96,5\t-3.64,38.95
                  </coordinates></LineString>
                  <name>beta</name>
                </Placemark>
                <Placemark><LineString><coordinates>10,20</coordinates></LineString></Placemark>
                """);

        List<Mission> missions = reader.read(f, 7.5);

        assertThat(missions).extracting(Mission::name).containsExactly("alpha", "beta", "m.kml#3");
        assertThat(missions).allSatisfy(m -> assertThat(m.source()).isEqualTo(f));
        assertThat(missions.get(0).items()).extracting(MissionItem::latDeg, MissionItem::lonDeg, MissionItem::altM)
                .containsExactly(tuple(39.48, -0.35, 7.5), tuple(39.47, -0.34, 7.5));
        assertThat(missions.get(1).waypoints()).extracting(MissionItem::lonDeg).containsExactly(-3.66, -3.65, -3.64);
        assertThat(missions.get(2).items()).singleElement().satisfies(i -> {
            assertThat(i.command()).isEqualTo(MissionItem.CMD_NAV_WAYPOINT);
            assertThat(i.frame()).isEqualTo(MissionItem.FRAME_GLOBAL_RELATIVE_ALT);
        });
    }

    @Test
    void defaultAltitudeIsTheFiveMetreMinimumAndNoNamespaceReadsTheSame() throws Exception {
        Path f = write(dir, "plain.kml", "<kml><Placemark><name> d </name><LineString><coordinates>"
                + "1,2 3,4</coordinates></LineString></Placemark></kml>");

        Mission m = reader.read(f).get(0);

        assertThat(m.name()).isEqualTo("d");
        assertThat(m.items()).extracting(MissionItem::altM).containsExactly(5.0, 5.0);
        assertThat(m.start().latDeg()).isEqualTo(2.0);
    }

    @Test
    void coordinateErrorsNameTheLineOfTheTupleEvenAcrossLines() {
        Path f = kml("""
                <Placemark><LineString><coordinates>
                  -0.35,39.48
                  -0.34,95.0
                </coordinates></LineString></Placemark>
                """);
        assertInputError(() -> reader.read(f), f, 6, "latitude 95.0 outside [-90, 90]");
    }

    @Test
    void longitudeOutOfRange() {
        Path f = kml("<Placemark><LineString><coordinates>-180.5,39.48</coordinates></LineString></Placemark>\n");
        assertInputError(() -> reader.read(f), f, 4, "longitude -180.5 outside");
    }

    @Test
    void nanAndNonNumericAndBadTuples() {
        Path nan = kml("<Placemark><LineString><coordinates>NaN,39</coordinates></LineString></Placemark>\n");
        assertInputError(() -> reader.read(nan), nan, 4, "longitude 'NaN' is not a finite number");

        Path text = write(dir, "t.kml", HEAD + "\n<Placemark><LineString><coordinates>1,north</coordinates>"
                + "</LineString></Placemark>\n" + TAIL);
        assertInputError(() -> reader.read(text), text, 5, "latitude 'north' is not a number");

        Path single = write(dir, "s.kml", HEAD + "<Placemark><LineString><coordinates>1 2</coordinates>"
                + "</LineString></Placemark>\n" + TAIL);
        assertInputError(() -> reader.read(single), single, 4, "coordinate '1' is not lon,lat[,alt]");
    }

    @Test
    void emptyLineStringIsAnEmptyMission() {
        Path f = kml("<Placemark>\n<LineString>\n<coordinates>   </coordinates></LineString></Placemark>\n");
        assertInputError(() -> reader.read(f), f, 5, "LineString with no coordinates");
    }

    @Test
    void fileWithoutLineString() {
        Path f = kml("<Placemark><name>pin</name><Point><coordinates>1,2</coordinates></Point></Placemark>\n");
        assertInputError(() -> reader.read(f), f, 0, "no Placemark with a LineString");
    }

    @Test
    void malformedXmlNamesTheParserLine() {
        Path f = kml("<Folder>\n<Placemark><name>x</name>\n</Folder>\n");
        assertInputError(() -> reader.read(f), f, 6, "malformed XML");
    }

    @Test
    void missingFile() {
        Path f = dir.resolve("nope.kml");
        assertInputError(() -> reader.read(f), f, 0, "file not found");
    }

    @Test
    void severalLineStringsInOnePlacemarkAreRefused() {
        Path f = kml("<Placemark><MultiGeometry>\n<LineString><coordinates>1,2</coordinates></LineString>\n"
                + "<LineString><coordinates>3,4</coordinates></LineString></MultiGeometry></Placemark>\n");
        assertInputError(() -> reader.read(f), f, 6, "more than one LineString");
    }

    @Test
    void externalEntitiesAreNotResolved() {
        Path secret = write(dir, "secret.txt", "-0.35,39.48");
        Path f = write(dir, "xxe.kml", "<?xml version=\"1.0\"?>\n<!DOCTYPE kml [<!ENTITY x SYSTEM \""
                + secret.toUri() + "\">]>\n<kml><Placemark><LineString><coordinates>&x;</coordinates>"
                + "</LineString></Placemark></kml>\n");
        assertThat(org.assertj.core.api.Assertions.catchThrowable(() -> reader.read(f)))
                .isInstanceOf(InputException.class)
                .hasMessageStartingWith(f.toString());
    }
}
