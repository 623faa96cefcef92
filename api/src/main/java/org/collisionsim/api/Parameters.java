package org.collisionsim.api;

import java.nio.file.Path;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Reads a protocol's properties file ({@code key = value} or {@code key: value}, {@code #} or {@code !}
 * comments) against its {@link Parameter}s: an unknown or repeated key, an empty value, a value of the wrong
 * type or out of range is an {@link InputException} naming file, line and key. Keys the file does not set keep
 * their defaults. The keys of {@link #MEDIUM} (the collision check, which the engine reads from the same file) are
 * accepted and left to the engine.
 */
public final class Parameters {

    /** The engine's keys every protocol file may set: how actual collisions are judged. */
    public static final List<Parameter> MEDIUM = List.of(
            Parameter.number("collision.checkPeriodMs", Parameter.Type.MILLIS, "ms", "500", 1,
                    Double.POSITIVE_INFINITY, "Period of the check for actual collisions"),
            // 0 would switch the check off without a word: the smallest volume is a centimetre
            Parameter.number("collision.distanceM", Parameter.Type.DECIMAL, "m", "5", 0.01, Double.POSITIVE_INFINITY,
                    "Radius of each drone's collision cylinder: closer horizontally, and ..."),
            Parameter.number("collision.altitudeM", Parameter.Type.DECIMAL, "m", "20", 0.01, Double.POSITIVE_INFINITY,
                    "... closer vertically than this half-height, two drones collide"));

    /** Every key of {@link #MEDIUM} at its default. */
    public static final ParameterValues MEDIUM_DEFAULTS = defaults(MEDIUM);

    private Parameters() {
    }

    /** Every parameter at its default. */
    public static ParameterValues defaults(List<Parameter> parameters) {
        Map<String, String> values = new LinkedHashMap<>();
        parameters.forEach(p -> values.put(p.key(), p.defaultValue()));
        return new ParameterValues(values);
    }

    /** The values of {@code parameters} in {@code file} (null: every default); see the class comment. */
    public static ParameterValues load(Path file, List<Parameter> parameters) throws InputException {
        return read(file, parameters, false);
    }

    /**
     * As {@link #load}, but only {@code parameters} are read and every other key is left alone (it belongs to
     * someone else reading the same file).
     */
    public static ParameterValues loadPart(Path file, List<Parameter> parameters) throws InputException {
        return read(file, parameters, true);
    }

    private static ParameterValues read(Path file, List<Parameter> parameters, boolean othersAllowed)
            throws InputException {
        Map<String, Parameter> byKey = new LinkedHashMap<>();
        parameters.forEach(p -> byKey.put(p.key(), p));
        if (file == null) {
            return defaults(parameters);
        }
        Map<String, String> values = new LinkedHashMap<>(defaults(parameters).asMap());
        Map<String, Integer> seenAt = new HashMap<>();
        List<String> lines = TextFiles.readLines(file);
        for (int i = 0; i < lines.size(); i++) {
            int lineNo = i + 1;
            String line = lines.get(i).strip();
            if (line.isEmpty() || line.startsWith("#") || line.startsWith("!")) {
                continue;
            }
            int eq = line.indexOf('=');
            int colon = line.indexOf(':');
            int sep = eq < 0 ? colon : colon < 0 ? eq : Math.min(eq, colon);
            if (sep < 0) {
                throw new InputException(file, lineNo, "expected key = value, got '" + line + "'");
            }
            String key = line.substring(0, sep).strip();
            String raw = line.substring(sep + 1).strip();
            Parameter p = byKey.get(key);
            if (p == null) {
                if (othersAllowed || MEDIUM.stream().anyMatch(m -> m.key().equals(key))) {
                    continue;
                }
                throw new InputException(file, lineNo, "unknown key '" + key + "' (known: "
                        + String.join(", ", byKey.keySet()) + ")");
            }
            Integer before = seenAt.putIfAbsent(key, lineNo);
            if (before != null) {
                throw new InputException(file, lineNo, key + ": already set on line " + before);
            }
            String problem = problem(p, raw);
            if (problem != null) {
                throw new InputException(file, lineNo, key + ": " + problem);
            }
            values.put(key, raw);
        }
        return new ParameterValues(values);
    }

    /** What is wrong with {@code raw} as a value of {@code p}, or null. */
    static String problem(Parameter p, String raw) {
        if (raw.isEmpty()) {
            return "missing value";
        }
        double v;
        switch (p.type()) {
            case TEXT:
                return null;
            case BOOLEAN:
                return raw.equals("true") || raw.equals("false") ? null : "must be true or false, got " + raw;
            case CHOICE:
                return p.choices().contains(raw) ? null : "must be " + p.range() + ", got " + raw;
            case DECIMAL:
                try {
                    v = Double.parseDouble(raw);
                } catch (NumberFormatException e) {
                    return "not a number: '" + raw + "'";
                }
                if (!Double.isFinite(v)) {
                    return "not a finite number: '" + raw + "'";
                }
                break;
            default:
                try {
                    v = Long.parseLong(raw);
                } catch (NumberFormatException e) {
                    return "not a whole number: '" + raw + "'";
                }
        }
        return v < p.min() || v > p.max() ? "must be " + p.range() + ", got " + raw : null;
    }
}
