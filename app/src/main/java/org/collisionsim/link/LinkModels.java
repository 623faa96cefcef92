package org.collisionsim.link;

import java.nio.file.Path;
import org.collisionsim.api.InputException;

/**
 * Reads the {@code --link} option: {@code unrestricted}, {@code fixed:R} (R metres), {@code 80211a},
 * {@code csma[:logdistance]} or {@code ns3[:FILE]} (FILE: a properties file of ns-3 settings).
 */
public final class LinkModels {

    private static final String USAGE =
            "expected unrestricted, fixed:R (R metres > 0), 80211a, csma, csma:logdistance, ns3 or ns3:FILE";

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
        if (s.equalsIgnoreCase("csma")) {
            return new CsmaLink(new ThesisLoss());
        }
        if (s.equalsIgnoreCase("csma:logdistance")) {
            return new CsmaLink(LogDistanceLoss.defaults());
        }
        if (s.equalsIgnoreCase("ns3")) {
            return Ns3Link.load(null);
        }
        if (s.regionMatches(true, 0, "ns3:", 0, 4) && s.length() > 4) {
            return Ns3Link.load(Path.of(s.substring(4)));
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
