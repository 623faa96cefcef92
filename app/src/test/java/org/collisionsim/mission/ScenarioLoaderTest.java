package org.collisionsim.mission;

import org.collisionsim.api.InputException;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.collisionsim.mission.InputAssertions.assertInputError;
import static org.collisionsim.mission.InputAssertions.write;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.collisionsim.geo.Geodesy;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class ScenarioLoaderTest {

    private static final Path THESIS = Path.of("missions", "thesis");
    private static final Path EXAMPLES = Path.of("missions", "examples");
    private static final String KML = "<kml><Placemark><LineString><coordinates>-0.35,39.48 -0.34,39.47"
            + "</coordinates></LineString></Placemark><Placemark><LineString><coordinates>-0.34,39.48 -0.35,39.47"
            + "</coordinates></LineString></Placemark></kml>";
    private static final String WPL = "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t39.48\t-0.35\t0\t1\n"
            + "1\t0\t3\t16\t0\t0\t0\t0\t39.48\t-0.35\t10\t1\n";

    @TempDir
    Path dir;

    private final ScenarioLoader loader = new ScenarioLoader();

    @ParameterizedTest
    @CsvSource({
            // folder, waypoints of drone 1 and 2, speeds, drone 1's start (lat, lon)
            "1-perpendicular,    2, 2,  10, 10, 39.48002291664762, -0.349832986208919",
            "2-head-on,          2, 2,  10, 10, 39.4837081827146, -0.34888297714526",
            "3-overtaking,       2, 2,   5, 10, 39.48170738501614, -0.3433909417208917",
            "4-skewed,           2, 2,  10, 10, 39.48295200366152, -0.347882127992527",
            "5-skewed-opposite,  2, 2,  10, 10, 39.48295200366152, -0.347882127992527",
            "6-crop-field,       6, 19, 10, 10, 38.97444382788777, -3.664540323594405"})
    void thesisScenarios(String folder, int wp1, int wp2, double speed1, double speed2, double lat1, double lon1)
            throws Exception {
        Scenario s = loader.load(THESIS.resolve(folder), 5, null);

        assertThat(s.name()).isEqualTo(folder);
        assertThat(s.droneCount()).isEqualTo(2);
        assertThat(s.missions()).extracting(Mission::name).containsExactly("drone 1", "drone 2");
        assertThat(s.mission(1).waypoints()).hasSize(wp1);
        assertThat(s.mission(2).waypoints()).hasSize(wp2);
        assertThat(s.speedsMps()).containsExactly(speed1, speed2);
        assertThat(s.mission(1).start().latDeg()).isEqualTo(lat1);
        assertThat(s.mission(1).start().lonDeg()).isEqualTo(lon1);
        assertThat(s.missions()).allSatisfy(m ->
                assertThat(m.items()).allSatisfy(i -> assertThat(i.altM()).isEqualTo(5.0)));
    }

    @Test
    void headOnAndSkewedOppositeFlyTheOtherRouteReversed() throws Exception {
        Scenario headOn = loader.load(THESIS.resolve("2-head-on"), 5, null);
        assertThat(headOn.mission(2).waypoints()).containsExactlyElementsOf(reversed(headOn.mission(1).waypoints()));

        Scenario skewed = loader.load(THESIS.resolve("4-skewed"), 5, null);
        Scenario opposite = loader.load(THESIS.resolve("5-skewed-opposite"), 5, null);
        assertThat(opposite.mission(1).items()).isEqualTo(skewed.mission(1).items());
        assertThat(opposite.mission(2).waypoints()).containsExactlyElementsOf(reversed(skewed.mission(2).waypoints()));
    }

    @Test
    void perpendicularStartMatchesTheReferenceFlightAndHeadsEast() throws Exception {
        Mission d1 = loader.load(THESIS.resolve("1-perpendicular"), 5, null).mission(1);
        // SPEC §5 reference flight: about 1.5 km, nearly due east.
        assertThat(Geodesy.horizontalDistanceM(d1.items().get(0).position(), d1.items().get(1).position()))
                .isBetween(1490.0, 1510.0);
        assertThat(d1.startHeadingDeg()).isBetween(90.0, 92.0);
    }

    @Test
    void exampleScenariosInBothQgcFormats() throws Exception {
        Scenario wpl = loader.load(EXAMPLES.resolve("qgc-wpl-crossing"), 5, null);
        assertThat(wpl.missions()).extracting(Mission::name).containsExactly("drone1", "drone2");
        assertThat(wpl.mission(1).items()).extracting(MissionItem::command).containsExactly(16, 16, 178, 16);
        assertThat(wpl.mission(2).takeOffAltitudeM()).isEqualTo(5.0);
        assertThat(wpl.speedsMps()).containsExactly(10.0, 10.0);

        Scenario plan = loader.load(EXAMPLES.resolve("qgc-plan-survey"), 5, null);
        assertThat(plan.droneCount()).isEqualTo(2);
        assertThat(plan.mission(1).waypoints()).hasSize(6);
        assertThat(plan.mission(2).waypoints()).hasSize(2);
        assertThat(plan.speedsMps()).containsExactly(5.0, 10.0);
    }

    @Test
    void waypointFilesAreOneDroneEachInNaturalNameOrder() throws Exception {
        for (String name : List.of("drone10.waypoints", "drone2.plan", "drone1.waypoints")) {
            if (name.endsWith(".plan")) {
                write(dir, name, "{\"mission\": {\"items\": [{\"type\": \"SimpleItem\", \"command\": 16,"
                        + " \"params\": [0, 0, 0, 0, 39.5, -0.3, 10]}]}}");
            } else {
                write(dir, name, WPL);
            }
        }
        write(dir, "notes.txt", "not a mission");
        write(dir, "speeds.txt", "1\n2\n3\n");

        Scenario s = loader.load(dir, 5, null);

        assertThat(s.missions()).extracting(Mission::name).containsExactly("drone1", "drone2", "drone10");
        assertThat(s.speedsMps()).containsExactly(1.0, 2.0, 3.0);
    }

    @Test
    void fewerDronesThanMissionsTakesTheFirstOnes() throws Exception {
        write(dir, "any.kml", KML);
        write(dir, "speeds.txt", "4\n");

        Scenario s = loader.load(dir, 5, 1);

        assertThat(s.droneCount()).isEqualTo(1);
        assertThat(s.speedsMps()).containsExactly(4.0);
        assertThat(s.mission(1).start().lonDeg()).isEqualTo(-0.35);
    }

    @Test
    void missionKmlWinsOverOtherKmlFiles() throws Exception {
        write(dir, "mission.kml", KML);
        write(dir, "draft.kml", "not even XML");
        write(dir, "speeds.txt", "1\n1\n");
        assertThat(loader.load(dir, 5, null).droneCount()).isEqualTo(2);
    }

    @Test
    void folderErrors() {
        Path missing = dir.resolve("nowhere");
        assertInputError(() -> loader.load(missing, 5, null), missing, 0, "scenario folder not found");

        Path file = write(dir, "file.kml", KML);
        assertInputError(() -> loader.load(file, 5, null), file, 0, "not a folder");

        Path empty = dir.resolve("empty");
        write(empty, "speeds.txt", "1\n");
        assertInputError(() -> loader.load(empty, 5, null), empty, 0, "no mission file");

        Path both = dir.resolve("both");
        write(both, "a.kml", KML);
        write(both, "b.waypoints", WPL);
        assertInputError(() -> loader.load(both, 5, null), both, 0, "both KML (a.kml) and waypoint files (b.waypoints)");

        Path several = dir.resolve("several");
        write(several, "a.kml", KML);
        write(several, "b.kml", KML);
        assertInputError(() -> loader.load(several, 5, null), several, 0, "several KML files (a.kml, b.kml)");
    }

    @Test
    void droneCountErrors() {
        Path s = dir.resolve("s");
        write(s, "mission.kml", KML);
        Path speeds = write(s, "speeds.txt", "10\n");

        assertInputError(() -> loader.load(s, 5, null), speeds, 0, "only 1 speed for 2 drones");
        assertInputError(() -> loader.load(s, 5, 3), s, 0, "3 drones asked for, but only 2 missions are available");
        assertThatThrownBy(() -> loader.load(s, 5, 0))
                .isInstanceOf(InputException.class).hasMessage("the number of drones must be at least 1, not 0");
    }

    @Test
    void missingSpeedsFileAndBadMissionFileAreReportedByName() {
        Path s = dir.resolve("s");
        write(s, "mission.kml", KML);
        assertInputError(() -> loader.load(s, 5, null), s.resolve("speeds.txt"), 0, "file not found");

        Path bad = dir.resolve("bad");
        Path kml = write(bad, "mission.kml", "<kml>\n<Placemark>\n");
        write(bad, "speeds.txt", "1\n");
        assertInputError(() -> loader.load(bad, 5, null), kml, 3, "malformed XML");
    }

    @Test
    void dispatchByExtension() throws Exception {
        Path wpl = write(dir, "one.WAYPOINTS", WPL);
        assertThat(MissionFormat.of(wpl)).contains(MissionFormat.QGC_WPL);
        assertThat(loader.readMissions(wpl, 5)).singleElement().extracting(Mission::name).isEqualTo("one");

        Path other = write(dir, "one.csv", "");
        assertInputError(() -> loader.readMissions(other, 5), other, 0, "not a mission file");
    }

    private static <T> List<T> reversed(List<T> list) {
        List<T> copy = new ArrayList<>(list);
        Collections.reverse(copy);
        return copy;
    }
}
