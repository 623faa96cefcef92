package org.collisionsim.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.tuple;
import static org.collisionsim.mission.InputAssertions.assertInputError;
import static org.collisionsim.mission.InputAssertions.write;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class QgcPlanReaderTest {

    @TempDir
    Path dir;

    private final QgcPlanReader reader = new QgcPlanReader();

    private Path plan(String items) {
        return write(dir, "survey.plan", """
                {
                    "fileType": "Plan",
                    "groundStation": "QGroundControl",
                    "mission": {
                        "cruiseSpeed": 15,
                        "firmwareType": 3,
                        "plannedHomePosition": [39.48, -0.35, 0],
                        "items": [
                """ + items + """
                        ]
                    },
                    "version": 1
                }
                """);
    }

    private static String simple(int command, String lat, String lon, String alt) {
        return "{\"type\": \"SimpleItem\", \"command\": " + command + ", \"frame\": 3, \"autoContinue\": true,"
                + " \"params\": [0, 0, 0, null, " + lat + ", " + lon + ", " + alt + "]}";
    }

    @Test
    void readsSimpleAndSurveyItemsWithoutHomeAndWithTheAltitudeFloor() throws Exception {
        Path f = plan(simple(22, "null", "null", "20") + ",\n"
                + simple(16, "39.481", "-0.351", "3") + ",\n"
                + "{\"type\": \"SimpleItem\", \"command\": 178, \"frame\": 2, \"autoContinue\": true,"
                + " \"params\": [1, 7.5, -1, 0, 0, 0, 0]},\n"
                + "{\"type\": \"ComplexItem\", \"complexItemType\": \"survey\", \"TransectStyleComplexItem\": {\n"
                + "   \"Items\": [" + simple(16, "39.482", "-0.352", "25") + ",\n"
                + "             " + simple(16, "39.483", "-0.352", "25") + "]}}\n");

        Mission m = reader.read(f, 5).get(0);

        assertThat(m.name()).isEqualTo("survey");
        assertThat(m.items()).extracting(MissionItem::command, MissionItem::latDeg, MissionItem::altM).containsExactly(
                tuple(16, 39.481, 5.0),
                tuple(178, 0.0, 0.0),
                tuple(16, 39.482, 25.0),
                tuple(16, 39.483, 25.0));
        assertThat(m.items().get(0).param4()).isNaN(); // null yaw: "unchanged"
        assertThat(m.items().get(1).param2()).isEqualTo(7.5f);
        assertThat(m.items().get(1).frame()).isEqualTo(MissionItem.FRAME_MISSION);
        assertThat(m.start().latDeg()).isEqualTo(39.481);
    }

    @Test
    void complexItemWithoutGeneratedItemsIsUnsupported() {
        Path f = plan(simple(16, "39.481", "-0.351", "10") + ",\n"
                + "{\"type\": \"ComplexItem\", \"complexItemType\": \"StructureScan\", \"polygon\": []}\n");
        assertInputError(() -> reader.read(f), f, 10, "ComplexItem 'StructureScan'");
    }

    @Test
    void itemErrorsNameTheItemLine() {
        Path range = plan(simple(16, "39.481", "-0.351", "10") + ",\n" + simple(16, "91", "-0.351", "10") + "\n");
        assertInputError(() -> reader.read(range), range, 10, "latitude 91.0 outside");

        Path params = plan("{\"type\": \"SimpleItem\", \"command\": 16, \"params\": [0, 0, 0]}\n");
        assertInputError(() -> reader.read(params), params, 9, "list of 7 numbers");

        Path text = plan(simple(16, "\"north\"", "-0.351", "10") + "\n");
        assertInputError(() -> reader.read(text), text, 9, "params[4] 'north' is not a number");

        Path type = plan("{\"type\": \"Fence\"}\n");
        assertInputError(() -> reader.read(type), type, 9, "unknown item type 'Fence'");
    }

    @Test
    void malformedJsonNamesTheParserLine() {
        Path f = plan(simple(16, "39.481", "-0.351", "10") + "\n,,\n");
        assertInputError(() -> reader.read(f), f, 10, "malformed JSON");
    }

    @Test
    void notAPlanAndEmptyPlan() {
        Path other = write(dir, "other.plan", "{\n  \"fileType\": \"Plan\"\n}\n");
        assertInputError(() -> reader.read(other), other, 1, "no mission.items");

        Path empty = plan("");
        assertInputError(() -> reader.read(empty), empty, 0, "no waypoint with a position");

        Path blank = write(dir, "blank.plan", "  \n");
        assertInputError(() -> reader.read(blank), blank, 0, "empty file");
    }

    @Test
    void missingFile() {
        Path f = dir.resolve("none.plan");
        assertInputError(() -> reader.read(f), f, 0, "file not found");
    }
}
