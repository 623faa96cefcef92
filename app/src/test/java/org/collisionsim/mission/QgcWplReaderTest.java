package org.collisionsim.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.tuple;
import static org.collisionsim.mission.InputAssertions.assertInputError;
import static org.collisionsim.mission.InputAssertions.write;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class QgcWplReaderTest {

    private static final String HOME = "0\t1\t0\t16\t0\t0\t0\t0\t39.48\t-0.35\t12\t1\n";

    @TempDir
    Path dir;

    private final QgcWplReader reader = new QgcWplReader();

    private Path wpl(String items) {
        return write(dir, "d1.waypoints", "QGC WPL 110\n" + HOME + items);
    }

    @Test
    void skipsHomeDropsLeadingTakeOffRaisesLowAltitudesAndPassesCommandsThrough() throws Exception {
        Path f = wpl("""
                1	0	3	22	0	0	0	0	0	0	20	1
                2	0	3	16	0	0	0	0	39.481	-0.351	2	1
                3  0  3  178  1  8  -1  0  0  0  0  1

                4	0	3	19	5	0	0	0	39.482	-0.352	30	1
                5	0	3	21	0	0	0	0	0	0	0	1
                """);

        Mission m = reader.read(f, 5).get(0);

        assertThat(m.name()).isEqualTo("d1");
        assertThat(m.items()).extracting(MissionItem::command, MissionItem::altM).containsExactly(
                tuple(MissionItem.CMD_NAV_WAYPOINT, 5.0),          // raised from 2 m
                tuple(MissionItem.CMD_DO_CHANGE_SPEED, 0.0),       // not positional: left alone
                tuple(MissionItem.CMD_NAV_LOITER_TIME, 30.0),
                tuple(MissionItem.CMD_NAV_LAND, 0.0));
        MissionItem speed = m.items().get(1);
        assertThat(speed.param1()).isEqualTo(1f);
        assertThat(speed.param2()).isEqualTo(8f);
        assertThat(speed.param3()).isEqualTo(-1f);
        assertThat(m.start().latDeg()).isEqualTo(39.481);
        assertThat(m.takeOffAltitudeM()).isEqualTo(5.0);
        assertThat(m.waypoints()).hasSize(2);
    }

    @Test
    void theItemMarkedCurrentIsTheFirstToFly() throws Exception {
        Path f = wpl("""
                1	0	3	16	0	0	0	0	39.481	-0.351	10	1
                2	1	3	178	1	6	-1	0	0	0	0	1
                3	0	3	16	0	0	0	0	39.483	-0.353	10	0
                4	0	3	16	0	0	0	0	39.484	-0.354	10	1
                """);

        Mission m = reader.read(f, 5).get(0);

        // current=1 sits on a command without a position: the mission starts at the next waypoint.
        assertThat(m.items()).extracting(MissionItem::latDeg).containsExactly(39.483, 39.484);
        assertThat(m.items().get(0).autocontinue()).isFalse();
    }

    @Test
    void withoutCurrentTheFirstWaypointIsTheStart() throws Exception {
        Path f = wpl("1\t0\t3\t16\t0\t0\t0\t0\t39.481\t-0.351\t10\t1\n"
                + "2\t0\t3\t16\t0\t0\t0\t0\t39.482\t-0.352\t10\t1\n");
        assertThat(reader.read(f, 5).get(0).items()).extracting(MissionItem::latDeg).containsExactly(39.481, 39.482);
    }

    @Test
    void badHeader() {
        Path f = write(dir, "x.waypoints", "\nQGC WPL 120\n" + HOME);
        assertInputError(() -> reader.read(f), f, 2, "expected the header 'QGC WPL 110'");
    }

    @Test
    void wrongFieldCountAndBadNumbersNameTheirLine() {
        Path fields = wpl("1\t0\t3\t16\t0\t0\t0\t0\t39.481\t-0.351\t10\n");
        assertInputError(() -> reader.read(fields), fields, 3, "expected 12 fields");

        Path lat = wpl("1\t0\t3\t16\t0\t0\t0\t0\t39,481\t-0.351\t10\t1\n");
        assertInputError(() -> reader.read(lat), lat, 3, "latitude '39,481' is not a number (use a dot");

        Path nan = wpl("1\t0\t3\t16\t0\t0\t0\t0\t39.481\t-0.351\tNaN\t1\n");
        assertInputError(() -> reader.read(nan), nan, 3, "altitude 'NaN' is not a finite number");

        Path cmd = wpl("1\t0\t3\tWAYPOINT\t0\t0\t0\t0\t39.481\t-0.351\t10\t1\n");
        assertInputError(() -> reader.read(cmd), cmd, 3, "command 'WAYPOINT' is not a whole number");

        Path flag = wpl("1\t2\t3\t16\t0\t0\t0\t0\t39.481\t-0.351\t10\t1\n");
        assertInputError(() -> reader.read(flag), flag, 3, "current must be 0 or 1");
    }

    @Test
    void coordinateOutOfRange() {
        Path f = wpl("1\t0\t3\t16\t0\t0\t0\t0\t39.481\t-0.351\t10\t1\n"
                + "2\t0\t3\t16\t0\t0\t0\t0\t39.481\t200\t10\t1\n");
        assertInputError(() -> reader.read(f), f, 4, "longitude 200.0 outside [-180, 180]");
    }

    @Test
    void emptyMissions() {
        Path onlyHome = wpl("");
        assertInputError(() -> reader.read(onlyHome), onlyHome, 0, "no waypoint with a position");

        Path noHome = write(dir, "h.waypoints", "QGC WPL 110\n");
        assertInputError(() -> reader.read(noHome), noHome, 0, "no items after the header");

        Path empty = write(dir, "e.waypoints", "");
        assertInputError(() -> reader.read(empty), empty, 0, "empty file");

        Path commandsOnly = wpl("1\t0\t3\t22\t0\t0\t0\t0\t0\t0\t20\t1\n2\t0\t3\t20\t0\t0\t0\t0\t0\t0\t0\t1\n");
        assertInputError(() -> reader.read(commandsOnly), commandsOnly, 0, "no waypoint with a position");

        Path currentAtEnd = wpl("1\t0\t3\t16\t0\t0\t0\t0\t39.481\t-0.351\t10\t1\n"
                + "2\t1\t3\t20\t0\t0\t0\t0\t0\t0\t0\t1\n");
        assertInputError(() -> reader.read(currentAtEnd), currentAtEnd, 4, "at or after the item marked current");
    }

    @Test
    void missingFile() {
        Path f = dir.resolve("none.waypoints");
        assertInputError(() -> reader.read(f), f, 0, "file not found");
    }
}
