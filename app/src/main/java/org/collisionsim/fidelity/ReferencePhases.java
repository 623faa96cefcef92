package org.collisionsim.fidelity;

import java.io.IOException;
import java.io.Reader;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Properties;
import java.util.TreeMap;
import org.collisionsim.api.InputException;

/**
 * Phases recorded once from a reference run (SITL), per drone id, as a small properties file that names the command
 * that made it: what the emulator is pinned to without SITL at hand. Keys per drone {@code d}: {@code d.takeOffS},
 * {@code d.accelerationS}, {@code d.cruiseS} (one value per leg, comma-separated), {@code d.turns}
 * ({@code durationS:cornerCutM} per waypoint between legs), {@code d.decelerationS}, {@code d.descentS},
 * {@code d.touchdownToDisarmS}, {@code d.totalS}.
 */
public final class ReferencePhases {

    private ReferencePhases() {
    }

    public static void write(Path file, String command, Map<Integer, FlightPhases> phases) throws IOException {
        StringBuilder out = new StringBuilder();
        out.append("# Flight phases of a reference run, seconds of each vehicle's own clock (see FlightPhases).\n");
        out.append("# Made with: ").append(command).append('\n');
        for (Map.Entry<Integer, FlightPhases> e : new TreeMap<>(phases).entrySet()) {
            String d = e.getKey() + ".";
            FlightPhases f = e.getValue();
            out.append(d).append("takeOffS=").append(num(f.takeOffS())).append('\n');
            out.append(d).append("accelerationS=").append(num(f.accelerationS())).append('\n');
            out.append(d).append("cruiseS=").append(String.join(",", f.cruiseS().stream().map(ReferencePhases::num)
                    .toList())).append('\n');
            out.append(d).append("turns=").append(String.join(",", f.turns().stream()
                    .map(t -> num(t.durationS()) + ":" + num(t.cornerCutM())).toList())).append('\n');
            out.append(d).append("decelerationS=").append(num(f.decelerationS())).append('\n');
            out.append(d).append("descentS=").append(num(f.descentS())).append('\n');
            out.append(d).append("touchdownToDisarmS=").append(num(f.touchdownToDisarmS())).append('\n');
            out.append(d).append("totalS=").append(num(f.totalS())).append('\n');
        }
        Files.writeString(file, out, StandardCharsets.UTF_8);
    }

    public static Map<Integer, FlightPhases> read(Path file) throws InputException {
        try {
            return parse(file, new StringReader(Files.readString(file, StandardCharsets.UTF_8)));
        } catch (IOException e) {
            throw new InputException(file, "cannot be read: " + e.getMessage());
        }
    }

    private static Map<Integer, FlightPhases> parse(Path file, Reader text) throws IOException, InputException {
        Properties p = new Properties();
        p.load(text);
        Map<Integer, FlightPhases> out = new TreeMap<>();
        for (String key : p.stringPropertyNames()) {
            if (!key.endsWith(".totalS")) {
                continue;
            }
            String d = key.substring(0, key.length() - "totalS".length());
            try {
                List<FlightPhases.Turn> turns = new ArrayList<>();
                for (String t : list(p.getProperty(d + "turns", ""))) {
                    String[] f = t.split(":");
                    turns.add(new FlightPhases.Turn(Double.parseDouble(f[0]), Double.parseDouble(f[1])));
                }
                out.put(Integer.parseInt(d.substring(0, d.length() - 1)), new FlightPhases(
                        value(p, d + "takeOffS"), value(p, d + "accelerationS"),
                        list(p.getProperty(d + "cruiseS", "")).stream().map(Double::parseDouble).toList(), turns,
                        value(p, d + "decelerationS"), value(p, d + "descentS"),
                        value(p, d + "touchdownToDisarmS"), value(p, d + "totalS")));
            } catch (RuntimeException e) {
                throw new InputException(file, "drone " + d.substring(0, d.length() - 1) + ": " + e.getMessage());
            }
        }
        if (out.isEmpty()) {
            throw new InputException(file, "no drone's phases in it (no key ending in .totalS)");
        }
        return out;
    }

    private static double value(Properties p, String key) {
        String v = p.getProperty(key);
        if (v == null) {
            throw new IllegalArgumentException("no " + key);
        }
        return Double.parseDouble(v);
    }

    private static List<String> list(String s) {
        return s.isBlank() ? List.of() : List.of(s.split(","));
    }

    private static String num(double v) {
        return String.format(Locale.ROOT, "%.2f", v);
    }
}
