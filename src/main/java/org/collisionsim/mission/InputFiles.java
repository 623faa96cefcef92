package org.collisionsim.mission;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/** Checks shared by the input readers, each failing with an {@link InputException} naming file and line. */
public final class InputFiles {

    private InputFiles() {
    }

    public static void requireFile(Path file) throws InputException {
        if (!Files.exists(file)) {
            throw new InputException(file, "file not found");
        }
        if (!Files.isRegularFile(file)) {
            throw new InputException(file, "not a file");
        }
        if (!Files.isReadable(file)) {
            throw new InputException(file, "cannot be read (permission denied)");
        }
    }

    /** The lines of a text file (UTF-8); a missing or unreadable file is one line naming it. */
    public static List<String> readLines(Path file) throws InputException {
        requireFile(file);
        try {
            return Files.readAllLines(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new InputException(file, "cannot be read: " + e.getMessage());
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
