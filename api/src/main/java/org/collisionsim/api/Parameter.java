package org.collisionsim.api;

import java.util.List;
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
 * @param choices      the values a {@link Type#CHOICE} may take (empty for the other types) @since 1.1.0
 */
public record Parameter(String key, String group, Type type, String unit, String defaultValue, double min, double max,
                        String description, List<String> choices) {

    public enum Type {
        /** A whole number. */
        INTEGER,
        /** A finite decimal number. */
        DECIMAL,
        /** A whole number of milliseconds, read as a {@link java.time.Duration}. */
        MILLIS,
        /** Any text. */
        TEXT,
        /** {@code true} or {@code false}. @since 1.1.0 */
        BOOLEAN,
        /** One of the parameter's {@link #choices()}. @since 1.1.0 */
        CHOICE
    }

    public Parameter {
        if (key.isBlank() || key.contains("=") || key.contains(":")) {
            throw new IllegalArgumentException("bad parameter key '" + key + "'");
        }
        choices = List.copyOf(choices);
        if ((type == Type.CHOICE) == choices.isEmpty()) {
            throw new IllegalArgumentException(key + ": a choice, and only a choice, lists its values");
        }
    }

    /** A parameter of any type but {@link Type#CHOICE} (the API's first form). */
    public Parameter(String key, String group, Type type, String unit, String defaultValue, double min, double max,
                     String description) {
        this(key, group, type, unit, defaultValue, min, max, description, List.of());
    }

    /** A number parameter with its group taken from the key's first part. */
    public static Parameter number(String key, Type type, String unit, String defaultValue, double min, double max,
                                   String description) {
        return new Parameter(key, group(key), type, unit, defaultValue, min, max, description);
    }

    /** A {@code true}/{@code false} parameter, its group taken from the key's first part. @since 1.1.0 */
    public static Parameter flag(String key, boolean defaultValue, String description) {
        return new Parameter(key, group(key), Type.BOOLEAN, "", Boolean.toString(defaultValue), 0, 0, description);
    }

    /** A parameter that takes one of {@code choices}, its group taken from the key's first part. @since 1.1.0 */
    public static Parameter choice(String key, String defaultValue, List<String> choices, String description) {
        return new Parameter(key, group(key), Type.CHOICE, "", defaultValue, 0, 0, description, choices);
    }

    private static String group(String key) {
        int dot = key.indexOf('.');
        return dot < 0 ? key : key.substring(0, dot);
    }

    /**
     * What is wrong with {@code value} as a value of this parameter (as a file would hold it), or null when it is
     * one: the check {@link Parameters#load} makes of every value, and the engine of every default. @since 1.1.0
     */
    public String problem(String value) {
        return Parameters.problem(this, value);
    }

    /** The allowed values in words: "[1, 120]", "&gt;= 0", "text", "true or false", "one of a, b, c". */
    public String range() {
        if (type == Type.TEXT) {
            return "text";
        }
        if (type == Type.BOOLEAN) {
            return "true or false";
        }
        if (type == Type.CHOICE) {
            return "one of " + String.join(", ", choices);
        }
        return max == Double.POSITIVE_INFINITY ? ">= " + number(min) : "[" + number(min) + ", " + number(max) + "]";
    }

    private static String number(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v) : String.format(Locale.ROOT, "%s", v);
    }
}
