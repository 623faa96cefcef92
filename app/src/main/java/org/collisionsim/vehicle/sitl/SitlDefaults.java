package org.collisionsim.vehicle.sitl;

import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.regex.Pattern;
import org.collisionsim.api.InputException;
import org.collisionsim.api.TextFiles;
import org.collisionsim.vehicle.Wind;

/**
 * A SITL parameter defaults file, checked up front: ArduCopter 3.5 does not report a bad line, it stops
 * booting (hangs) with "Invalid param in defaults file", so a mistake must be caught before any start.
 */
public final class SitlDefaults {

    /** SITL 3.5 reads the file in short chunks: a longer line, even a comment, is split into bogus names. */
    static final int MAX_LINE_CHARS = 99;
    /** ArduPilot parameter names have at most 16 characters. */
    private static final Pattern ENTRY = Pattern.compile("[A-Z][A-Z0-9_]{0,15}[ \t,]+[-+0-9.eE]+");

    private final Path file;
    private final String text;

    private SitlDefaults(Path file, String text) {
        this.file = file;
        this.text = text;
    }

    public static SitlDefaults load(Path file) throws InputException {
        List<String> lines = TextFiles.readLines(file);
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i);
            if (line.length() > MAX_LINE_CHARS) {
                throw new InputException(file, i + 1, "line longer than " + MAX_LINE_CHARS
                        + " characters (SITL 3.5 misreads it)");
            }
            String entry = line.strip();
            if (!entry.isEmpty() && !entry.startsWith("#") && !ENTRY.matcher(entry).matches()) {
                throw new InputException(file, i + 1, "expected NAME VALUE (a parameter and a number): " + entry);
            }
        }
        return new SitlDefaults(file, String.join("\n", lines) + "\n");
    }

    /** This file plus SITL's own wind: SIM_WIND_SPD (m/s), SIM_WIND_DIR (degrees, from), SIM_WIND_TURB (m/s). */
    public SitlDefaults withWind(Wind wind) {
        if (wind.calm()) {
            return this;
        }
        return new SitlDefaults(file, text + String.format(Locale.ROOT, "# Added by CollisionSimulator: --wind %s%n"
                + "SIM_WIND_SPD %s%nSIM_WIND_DIR %s%nSIM_WIND_TURB %s%n", wind.spec(), wind.speedMps(), wind.fromDeg(),
                wind.turbulenceMps()));
    }

    public Path file() {
        return file;
    }

    /**
     * This file plus the drone's own system id, so that drones on one link are told apart (SPEC section 5;
     * 8-bit system ids, hence at most 255 drones).
     */
    String forDrone(int droneId) {
        return text + "# Added by CollisionSimulator for this drone.\nSYSID_THISMAV " + droneId + "\n";
    }
}
