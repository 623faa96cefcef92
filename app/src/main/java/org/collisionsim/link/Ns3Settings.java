package org.collisionsim.link;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.InputException;
import org.collisionsim.api.Parameter;
import org.collisionsim.api.Parameter.Type;
import org.collisionsim.api.Parameters;

/**
 * The keys of an {@code ns3:FILE} properties file, as the ns-3 program reads them on its {@code init} line, with
 * their defaults (docs/link.md says why each): ns-3's own 802.11a defaults but the thesis' 5 dBi antennas.
 */
public final class Ns3Settings {

    static final List<Parameter> PARAMETERS = List.of(
            text("phy", "yans", "PHY model: yans (per-frame SNR) or spectrum (power spectral densities)"),
            text("rate", "OfdmRate6Mbps", "802.11a rate of the broadcast frames (OfdmRate6Mbps ... OfdmRate54Mbps)"),
            number("txPowerDbm", "dBm", "16.0206", -50, 40, "Transmit power (ns-3's default, 40 mW)"),
            number("txGainDbi", "dBi", "5", -20, 40, "Transmit antenna gain (the thesis' 5 dBi)"),
            number("rxGainDbi", "dBi", "5", -20, 40, "Receive antenna gain (the thesis' 5 dBi)"),
            number("noiseFigureDb", "dB", "7", 0, 40, "Receiver noise figure (ns-3's default)"),
            Parameter.number("channel", Type.INTEGER, "", "36", 36, 165, "5 GHz channel number (36: 5180 MHz)"),
            text("loss", "logdistance", "Propagation loss: logdistance, friis, tworayground or nakagami "
                    + "(log-distance with Nakagami fading)"),
            number("lossExponent", "", "3", 1, 6, "Log-distance path loss exponent (ns-3's default)"),
            number("referenceLossDb", "dB", "46.6777", 0, 200, "Log-distance loss at 1 m (ns-3's, for 5.15 GHz)"),
            number("nakagamiM", "", "1", 0.1, 100, "Nakagami fading m (1: Rayleigh; larger: a steadier channel)"),
            text("delay", "constant", "Propagation delay: constant (speed of light) or random"));

    private Ns3Settings() {
    }

    /** The settings of {@code file} over the defaults (null: the defaults), in the order above. */
    static Map<String, String> read(Path file) throws InputException {
        return Parameters.load(file, PARAMETERS).asMap();
    }

    private static Parameter text(String key, String defaultValue, String description) {
        return new Parameter(key, "ns3", Type.TEXT, "", defaultValue, 0, 0, description);
    }

    private static Parameter number(String key, String unit, String defaultValue, double min, double max,
                                    String description) {
        return new Parameter(key, "ns3", Type.DECIMAL, unit, defaultValue, min, max, description);
    }
}
