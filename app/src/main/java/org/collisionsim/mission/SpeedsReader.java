package org.collisionsim.mission;

import org.collisionsim.api.InputException;
import org.collisionsim.api.TextFiles;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Reads a speeds file (SPEC §4): one decimal speed in m/s per line, drone 1 first. Blank lines and everything
 * after a {@code #} are ignored. Stateless and thread-safe.
 */
public final class SpeedsReader {

    /**
     * @return the speeds in file order (possibly empty: whether there are enough is for the caller to say)
     * @throws InputException for a missing file, or a speed that is not a positive finite number, with its line
     */
    public List<Double> read(Path file) throws InputException {
        List<String> lines = TextFiles.readLines(file);
        List<Double> speeds = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            String text = lines.get(i);
            int hash = text.indexOf('#');
            text = (hash >= 0 ? text.substring(0, hash) : text).strip();
            if (text.startsWith("\uFEFF")) {
                text = text.substring(1).strip();
            }
            if (text.isEmpty()) {
                continue;
            }
            double v = InputFiles.parseNumber(file, i + 1, "speed", text);
            if (v <= 0) {
                throw new InputException(file, i + 1, "speed " + text + " m/s must be greater than 0");
            }
            speeds.add(v);
        }
        return speeds;
    }
}
