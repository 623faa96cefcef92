package org.collisionsim.link;

import org.collisionsim.mission.InputException;

/** Reads the {@code --link} option: {@code unrestricted}, {@code fixed:R} (R metres) or {@code 80211a}. */
public final class LinkModels {

    private static final String USAGE = "expected unrestricted, fixed:R (R metres > 0) or 80211a";

    private LinkModels() {
    }

    public static LinkModel parse(String spec) throws InputException {
        String s = spec == null ? "" : spec.trim();
        if (s.equalsIgnoreCase("unrestricted")) {
            return new Unrestricted();
        }
        if (s.equalsIgnoreCase("80211a")) {
            return new Wifi80211a();
        }
        if (s.regionMatches(true, 0, "fixed:", 0, 6)) {
            try {
                double range = Double.parseDouble(s.substring(6).trim());
                if (range > 0 && !Double.isInfinite(range)) {
                    return new FixedRange(range);
                }
            } catch (NumberFormatException e) {
                // reported below with the whole option
            }
        }
        throw new InputException("--link: " + USAGE + ", got '" + spec + "'");
    }
}
