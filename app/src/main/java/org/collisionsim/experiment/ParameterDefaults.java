package org.collisionsim.experiment;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.collisionsim.api.Parameter;

/**
 * Checks a plug-in's parameter defaults when it loads. A default is used as written wherever a file does not set its
 * key, and written into a battery's protocol.properties, so one that no file could hold (the wrong type, out of
 * range) would fail later as a bare NumberFormatException or blame a file the user never wrote. The check is the
 * API's own ({@link Parameter#problem}), the one every value of a file gets.
 */
final class ParameterDefaults {

    private ParameterDefaults() {
    }

    /** What is wrong with the first bad default of {@code parameters}, naming its key, or null when none is. */
    static String problem(List<Parameter> parameters) {
        Set<String> keys = new HashSet<>();
        for (Parameter p : parameters) {
            String value = p.defaultValue();
            if (!keys.add(p.key())) {
                return "parameter " + p.key() + " is listed twice";
            }
            if (value == null) {
                return "parameter " + p.key() + " has no default";
            }
            if (!value.equals(value.strip()) || value.lines().count() > 1) {
                // a file's value is read stripped, on one line: this default is not what a file would give
                return "the default of " + p.key() + ", '" + value + "', has spaces around it or spans lines";
            }
            String problem = p.problem(value);
            if (problem != null) {
                return "the default of " + p.key() + ": " + problem;
            }
        }
        return null;
    }
}
