package org.collisionsim.api;

import java.util.Locale;

/**
 * One parameter of a protocol's properties file, as {@code collisionsim protocols} lists it and as
 * {@link Parameters#load} checks it.
 *
 * @param key          the file key, e.g. {@code risk.distanceM}
 * @param group        what it belongs to, for listings (by convention the key's first part)
 * @param type         how its value is written
 * @param unit         "m", "ms", "m/s", ... or "" for none
 * @param defaultValue its value when the file does not set it, as written in a file
 * @param min          smallest value allowed (numbers only)
 * @param max          largest value allowed (numbers only; {@link Double#POSITIVE_INFINITY} for no limit)
 * @param description  one line
 */
public record Parameter(String key, String group, Type type, String unit, String defaultValue, double min, double max,
                        String description) {

    public enum Type {
        /** A whole number. */
        INTEGER,
        /** A finite decimal number. */
        DECIMAL,
        /** A whole number of milliseconds, read as a {@link java.time.Duration}. */
        MILLIS,
        /** Any text. */
        TEXT
    }

    public Parameter {
        if (key.isBlank() || key.contains("=") || key.contains(":")) {
            throw new IllegalArgumentException("bad parameter key '" + key + "'");
        }
    }

    /** A number parameter with its group taken from the key's first part. */
    public static Parameter number(String key, Type type, String unit, String defaultValue, double min, double max,
                                   String description) {
        int dot = key.indexOf('.');
        return new Parameter(key, dot < 0 ? key : key.substring(0, dot), type, unit, defaultValue, min, max,
                description);
    }

    /** The allowed values in words: "[1, 120]", "&gt;= 0", "text". */
    public String range() {
        if (type == Type.TEXT) {
            return "text";
        }
        return max == Double.POSITIVE_INFINITY ? ">= " + number(min) : "[" + number(min) + ", " + number(max) + "]";
    }

    private static String number(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v) : String.format(Locale.ROOT, "%s", v);
    }
}
