package org.collisionsim.mission;

import java.nio.file.Path;
import org.collisionsim.api.InputException;

/**
 * Checks shared by the mission readers, each failing with an {@link InputException} naming file and line; files are
 * read with {@link org.collisionsim.api.TextFiles}.
 */
final class InputFiles {

    /** Most mission items in one file: MAVLink counts a mission's items in 16 bits, home and LAND included. */
    static final int MAX_ITEMS = 65_000;

    private InputFiles() {
    }

    /** Refuses a file once it holds more mission items than a vehicle can take. */
    static void checkItemCount(Path file, int line, int items) throws InputException {
        if (items > MAX_ITEMS) {
            throw new InputException(file, line, "more than " + MAX_ITEMS + " mission items in one file");
        }
    }

    /** A finite decimal number; {@code what} names the field in the message. */
    static double parseNumber(Path file, int line, String what, String text) throws InputException {
        double v;
        try {
            v = Double.parseDouble(text);
        } catch (NumberFormatException e) {
            String hint = text.contains(",") ? " (use a dot for decimals)" : "";
            throw new InputException(file, line, what + " '" + text + "' is not a number" + hint);
        }
        if (!Double.isFinite(v)) {
            throw new InputException(file, line, what + " '" + text + "' is not a finite number");
        }
        return v;
    }

    static void checkLatLon(Path file, int line, double latDeg, double lonDeg) throws InputException {
        if (latDeg < -90 || latDeg > 90) {
            throw new InputException(file, line, "latitude " + latDeg + " outside [-90, 90]");
        }
        if (lonDeg < -180 || lonDeg > 180) {
            throw new InputException(file, line, "longitude " + lonDeg + " outside [-180, 180]");
        }
    }

    /** The file name without its extension, for a default mission name. */
    static String baseName(Path file) {
        String name = file.getFileName().toString();
        int dot = name.lastIndexOf('.');
        return dot > 0 ? name.substring(0, dot) : name;
    }
}
