package org.collisionsim.api;

import java.time.Duration;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/** The checked values of a properties file by key ({@link Parameters#load}), every key present. */
public final class ParameterValues {

    private final Map<String, String> values;

    ParameterValues(Map<String, String> values) {
        this.values = Collections.unmodifiableMap(new LinkedHashMap<>(values));
    }

    /** Every value as written, in parameter order: what a {@link Protocol#parameters()} returns. */
    public Map<String, String> asMap() {
        return values;
    }

    public String text(String key) {
        String v = values.get(key);
        if (v == null) {
            throw new IllegalArgumentException("no parameter '" + key + "'");
        }
        return v;
    }

    /** @throws IllegalArgumentException naming the key when its value is not a whole number */
    public long integer(String key) {
        try {
            return Long.parseLong(text(key));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(key + ": not a whole number: '" + text(key) + "'", e);
        }
    }

    /** @throws IllegalArgumentException naming the key when its value is not a number */
    public double decimal(String key) {
        try {
            return Double.parseDouble(text(key));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(key + ": not a number: '" + text(key) + "'", e);
        }
    }

    public Duration millis(String key) {
        return Duration.ofMillis(integer(key));
    }

    /** A {@link Parameter.Type#BOOLEAN} value. @since 1.1.0 */
    public boolean flag(String key) {
        return Boolean.parseBoolean(text(key));
    }
}
