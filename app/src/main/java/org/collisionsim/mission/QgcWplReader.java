package org.collisionsim.mission;

import org.collisionsim.api.InputException;
import org.collisionsim.api.TextFiles;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Reads a QGroundControl / Mission Planner waypoint file, {@code QGC WPL 110}: one mission per file. After the
 * header line, one item per line, fields separated by tabs or spaces:
 * {@code seq current frame command p1 p2 p3 p4 lat lon alt autocontinue}. The first item is home and is not
 * flown. Blank lines are skipped; the order of the lines is the order of the mission ({@code seq} is not
 * checked). The mission is named after the file, without extension.
 *
 * <p>Rules (SPEC §4): the first item marked {@code current = 1} after home is the first one flown, else the
 * first item; if it has no position, the next item with one is. Items before it are <em>dropped</em>, not
 * refused: files saved by QGroundControl usually begin with a TAKEOFF at "here", and the simulator takes off by
 * itself and sets the speed from the speeds file when the test starts, so leading commands would be redundant
 * or overridden. Positional items below the minimum flight altitude are raised to it; other commands
 * (DO_CHANGE_SPEED, LOITER_TIME, RTL, LAND, ...) pass through unchanged.
 */
public final class QgcWplReader implements MissionReader {

    private static final String HEADER = "QGC WPL 110";
    private static final int FIELDS = 12;

    @Override
    public List<Mission> read(Path file, double minAltitudeM) throws InputException {
        List<String> lines = TextFiles.readLines(file);
        int first = 0;
        while (first < lines.size() && lines.get(first).isBlank()) {
            first++;
        }
        if (first == lines.size()) {
            throw new InputException(file, "empty file: expected the header '" + HEADER + "'");
        }
        String header = lines.get(first).strip().replaceAll("\\s+", " ");
        if (header.startsWith("\uFEFF")) {
            header = header.substring(1);
        }
        if (!header.equals(HEADER)) {
            throw new InputException(file, first + 1, "expected the header '" + HEADER + "', found '" + header + "'");
        }
        List<QgcMissionRules.Item> items = new ArrayList<>();
        boolean homeSeen = false;
        for (int i = first + 1; i < lines.size(); i++) {
            String text = lines.get(i).strip();
            if (text.isEmpty()) {
                continue;
            }
            QgcMissionRules.Item item = parse(file, i + 1, text);
            if (homeSeen) {
                items.add(item);
            }
            homeSeen = true;
        }
        if (!homeSeen) {
            throw new InputException(file, "no items after the header (empty mission)");
        }
        return List.of(QgcMissionRules.mission(file, InputFiles.baseName(file), items, minAltitudeM));
    }

    private static QgcMissionRules.Item parse(Path file, int line, String text) throws InputException {
        String[] f = text.split("\\s+");
        if (f.length != FIELDS) {
            throw new InputException(file, line, "expected " + FIELDS
                    + " fields (seq current frame command p1 p2 p3 p4 lat lon alt autocontinue), found " + f.length);
        }
        integer(file, line, "seq", f[0]);
        boolean current = flag(file, line, "current", f[1]);
        int frame = integer(file, line, "frame", f[2]);
        int command = integer(file, line, "command", f[3]);
        float[] p = new float[4];
        for (int k = 0; k < 4; k++) {
            p[k] = (float) InputFiles.parseNumber(file, line, "param" + (k + 1), f[4 + k]);
        }
        double lat = InputFiles.parseNumber(file, line, "latitude", f[8]);
        double lon = InputFiles.parseNumber(file, line, "longitude", f[9]);
        double alt = InputFiles.parseNumber(file, line, "altitude", f[10]);
        boolean autocontinue = flag(file, line, "autocontinue", f[11]);
        return new QgcMissionRules.Item(line, current,
                new MissionItem(command, frame, p[0], p[1], p[2], p[3], lat, lon, alt, autocontinue));
    }

    private static int integer(Path file, int line, String what, String text) throws InputException {
        try {
            return Integer.parseInt(text);
        } catch (NumberFormatException e) {
            throw new InputException(file, line, what + " '" + text + "' is not a whole number");
        }
    }

    private static boolean flag(Path file, int line, String what, String text) throws InputException {
        int v = integer(file, line, what, text);
        if (v != 0 && v != 1) {
            throw new InputException(file, line, what + " must be 0 or 1, found " + v);
        }
        return v == 1;
    }
}
