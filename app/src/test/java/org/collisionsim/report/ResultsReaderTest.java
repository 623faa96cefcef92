package org.collisionsim.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A results folder read back as ReportWriter and the desktop write it, and the one line when it is not one. */
class ResultsReaderTest {

    @TempDir
    Path temp;

    private static final TrackSample A = new TrackSample(1.5, 39.48, -0.35, 5, 726_000, 4_373_000, 10, 90, "AUTO", true,
            11.5);
    private static final TrackSample B = new TrackSample(2.5, 39.4801, -0.3501, 6, 726_001, 4_373_011, 9.5, 91,
            "BRAKE", false, Double.NaN);

    private Path written() throws Exception {
        RunResult r = Results.run("on", "completed", null, List.of(Results.drone(1, 100, Results.states(100, 0, 0,
                0), List.of(A, B))), List.of(), 30);
        new ReportWriter().write(r, Map.of(1, List.of(new GeoPoint(39.48, -0.35, 0), new GeoPoint(39.49, -0.36,
                20))), temp);
        return temp;
    }

    @Test
    void readsTheTracksTheMissionsAndTheProtocolStatesBack() throws Exception {
        Path dir = written();
        ProtocolStates states = new ProtocolStates();
        states.observe(1, 1.0, "NORMAL");
        states.observe(1, 1.2, "NORMAL");
        states.observe(1, 2.0, "STAND_STILL");
        ProtocolStates.write(states.changes(), dir);

        ResultsReader.Folder f = new ResultsReader().read(dir);
        assertThat(f.result().drones().get(0).track()).containsExactly(A, B);
        assertThat(f.missions().get(1)).hasSize(2);
        assertThat(f.missions().get(1).get(1).latDeg()).isEqualTo(39.49);
        assertThat(f.states().get(1)).containsExactly(new ProtocolStates.Change(1.0, "NORMAL"),
                new ProtocolStates.Change(2.0, "STAND_STILL"));
    }

    @Test
    void aFolderWithoutTheDesktopsStatesHasNone() throws Exception {
        assertThat(new ResultsReader().read(written()).states()).isEmpty();
    }

    @Test
    void aTrackWrittenBeforeTheArmedAndVehicleClockColumnsReadsArmedAndNaN() throws Exception {
        Path dir = written();
        Files.writeString(dir.resolve("drone-1.csv"), "timeS,lat,lon,relativeAltM,utmX,utmY,groundSpeedMps,"
                + "headingDeg,mode\n1,39.48,-0.35,5,0,0,0,0,AUTO\n");
        assertThat(new ResultsReader().read(dir).result().drones().get(0).track().get(0))
                .satisfies(t -> assertThat(t.vehicleTimeS()).isNaN(), t -> assertThat(t.armed()).isTrue());
    }

    @Test
    void aSummaryWrittenBeforeTheHorizontalAndVerticalSeparationsStillReads() throws Exception {
        Path dir = written();
        // as the writer wrote it before: a collision's 3D distance only, one minimum separation, no collision.* keys
        Files.writeString(dir.resolve("summary.json"), """
                {"scenario":"2-head-on","backend":"emulated","protocol":"none","speedup":null,"seed":1,
                 "outcome":"completed","testDurationS":166.1,
                 "drones":[{"id":1,"speedMps":10.0,"flightTimeS":166.1,"landed":true,"waypointsReached":2,
                   "stateTimesS":{"NORMAL":166.1},"risksSolved":0,"emergencyLanded":false,"counters":{},
                   "mavlinkResends":0}],
                 "collisions":[{"drones":[1,2],"timeS":83.7,"distanceM":4.012}],"minSeparationM":0.0,
                 "beacons":{"sent":0,"delivered":0,"lostByModel":0,"malformed":0,"foreign":0},
                 "configuration":{"scenario":"missions/thesis/2-head-on","protocol":"none"},"warnings":[]}
                """);

        RunResult r = new ResultsReader().read(dir).result();

        assertThat(r.collisions()).singleElement().satisfies(c -> {
            assertThat(c.distanceM()).isEqualTo(4.012);
            assertThat(c.horizontalM()).isNaN();
            assertThat(c.verticalM()).isNaN();
        });
        assertThat(r.minSeparationM()).isEqualTo(0.0);
        assertThat(r.minHorizontalSeparationM()).isNaN();
        assertThat(r.minVerticalSeparationM()).isNaN();
        assertThat(SummaryText.format(r)).contains("COLLISION between drones 1 and 2 at 1:24 (83.7 s): 4.0 m apart\n",
                "  horizontal:        n/a");
    }

    @Test
    void whatIsWrongIsOneLineNamingTheFileAndTheLine() throws Exception {
        Path dir = written();
        Files.writeString(dir.resolve(ProtocolStates.FILE), "timeS,drone,state\n1.0,1\n");
        assertThatThrownBy(() -> new ResultsReader().read(dir)).isInstanceOf(InputException.class)
                .hasMessage(dir.resolve(ProtocolStates.FILE) + ":2: expected timeS,drone,state, got '1.0,1'");
        Files.delete(dir.resolve(ProtocolStates.FILE));
        Files.writeString(dir.resolve("drone-1.csv"), "timeS,lat\n1,2\n");
        assertThatThrownBy(() -> new ResultsReader().read(dir)).hasMessage(dir.resolve("drone-1.csv")
                + ":1: no column lon in the header (expected timeS,lat,lon,relativeAltM,utmX,utmY,groundSpeedMps,"
                + "headingDeg,mode)");
        Files.writeString(dir.resolve("drone-1.csv"), "timeS,lat,lon,relativeAltM,utmX,utmY,groundSpeedMps,"
                + "headingDeg,mode\n1,39.48,-0.35,5,0,0,0,0,AUTO\n2,139.48,-0.35,5,0,0,0,0,AUTO\n");
        assertThatThrownBy(() -> new ResultsReader().read(dir)).hasMessage(dir.resolve("drone-1.csv")
                + ":3: not a position: 139.48, -0.35");
        Files.delete(dir.resolve("drone-1.csv"));
        assertThatThrownBy(() -> new ResultsReader().read(dir)).hasMessageStartingWith(dir.resolve("drone-1.csv")
                + ": missing");
        Files.writeString(dir.resolve("summary.json"), "{not json");
        assertThatThrownBy(() -> new ResultsReader().read(dir)).hasMessageStartingWith(dir.resolve("summary.json")
                + ": not a results summary: ").satisfies(e -> assertThat(e.getMessage()).doesNotContain("\n"));
    }
}
