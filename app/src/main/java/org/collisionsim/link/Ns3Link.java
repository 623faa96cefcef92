package org.collisionsim.link;

import java.io.IOException;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.collisionsim.api.InputException;

/**
 * {@code --link ns3[:FILE]}: every drone a node of an ns-3 802.11a adhoc network ({@link Ns3Process}), with the
 * settings of FILE ({@link Ns3Settings}) over the defaults.
 *
 * @param file     the settings file, null for the defaults
 * @param settings every setting, as the ns-3 program reads them (so a run's summary records them all)
 * @param binary   the built ns-3 program
 */
public record Ns3Link(Path file, Map<String, String> settings, Path binary) implements SharedChannel {

    /** 2³² − 1: ns-3's seeds are 32-bit and must not be 0. */
    private static final long SEEDS = 0xffffffffL;
    private static final Pattern RATE = Pattern.compile("OfdmRate(\\d+)Mbps");

    public Ns3Link {
        settings = Collections.unmodifiableMap(new LinkedHashMap<>(settings)); // in order: the same init line
    }

    /**
     * Reads the settings, builds the ns-3 program if need be and has it check them, so that a bad setting or a
     * missing ns-3 is refused in one line before anything flies.
     */
    public static Ns3Link load(Path file) throws InputException {
        Map<String, String> settings = Ns3Settings.read(file);
        try {
            Path binary = Ns3Program.ready(Path.of(System.getProperty("collisionsim.home", ".")));
            Ns3Process.start(binary, settings, 1, 1, 0).close();
            return new Ns3Link(file, settings, binary);
        } catch (IOException | InvalidPathException e) {
            String why = e.getMessage();
            throw file == null ? new InputException("--link ns3: " + why) : new InputException(file, why);
        }
    }

    /** ns-3's seed and run index both come from {@code seed}, so a run's --seed fixes every ns-3 draw. */
    @Override
    public Channel open(int nodes, long seed) throws IOException {
        return Ns3Process.start(binary, settings, nodes, 1 + Long.remainderUnsigned(seed, SEEDS),
                Long.divideUnsigned(seed, SEEDS));
    }

    /** The rate of the settings ({@code OfdmRate12Mbps} is 12; ns-3 has refused any other name at load). */
    @Override
    public int rateMbps() {
        Matcher m = RATE.matcher(settings.get("rate"));
        return m.lookingAt() ? Integer.parseInt(m.group(1)) : SharedChannel.super.rateMbps();
    }

    @Override
    public String spec() {
        return file == null ? "ns3" : "ns3:" + file;
    }
}
