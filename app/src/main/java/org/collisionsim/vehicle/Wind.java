package org.collisionsim.vehicle;

import java.util.Locale;
import org.collisionsim.api.InputException;

/**
 * The wind every vehicle of a run flies in, as ArduCopter SITL's SIM_WIND_SPD / SIM_WIND_DIR / SIM_WIND_TURB
 * take it.
 *
 * @param speedMps      mean wind speed
 * @param fromDeg       direction the wind blows from, degrees clockwise from north
 * @param turbulenceMps size of the gusts around the mean (standard deviation of each component)
 */
public record Wind(double speedMps, double fromDeg, double turbulenceMps) {

    public static final Wind CALM = new Wind(0, 0, 0);

    public boolean calm() {
        return speedMps == 0 && turbulenceMps == 0;
    }

    /** {@code SPEED,DIR[,TURBULENCE]}, e.g. {@code 5,270} or {@code 5,270,1.5}. */
    public static Wind parse(String option, String text) throws InputException {
        String[] parts = text.split(",", -1);
        if (parts.length < 2 || parts.length > 3) {
            throw new InputException(option + ": expected SPEED,DIR[,TURBULENCE] (m/s, degrees from north, m/s), "
                    + "got '" + text + "'");
        }
        double speed = number(option, parts[0], text);
        double dir = number(option, parts[1], text);
        double turbulence = parts.length == 3 ? number(option, parts[2], text) : 0;
        if (speed < 0 || speed > 50) {
            throw new InputException(option + ": wind speed must be 0..50 m/s, got " + parts[0].strip());
        }
        if (dir < 0 || dir >= 360) {
            throw new InputException(option + ": wind direction must be 0..360 degrees (from north), got "
                    + parts[1].strip());
        }
        if (turbulence < 0 || turbulence > 20) {
            throw new InputException(option + ": turbulence must be 0..20 m/s, got " + parts[2].strip());
        }
        return new Wind(speed, dir, turbulence);
    }

    private static double number(String option, String part, String text) throws InputException {
        try {
            double v = Double.parseDouble(part.strip());
            if (Double.isFinite(v)) {
                return v;
            }
        } catch (NumberFormatException e) {
            // reported below
        }
        throw new InputException(option + ": '" + part.strip() + "' is not a number in '" + text + "'");
    }

    /** The option's own notation, so that a run's configuration can be given back to {@code --wind}. */
    public String spec() {
        return String.format(Locale.ROOT, "%s,%s,%s", trim(speedMps), trim(fromDeg), trim(turbulenceMps));
    }

    private static String trim(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }
}
