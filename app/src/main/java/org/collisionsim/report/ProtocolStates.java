package org.collisionsim.report;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.collisionsim.api.InputException;

/**
 * Each drone's protocol state over time (one row per change), as the engine sampled it during the test or the
 * desktop saw it in the run's snapshots, kept in a results folder as protocol-states.csv ({@code timeS,drone,state},
 * timeS on the clock of drone-&lt;id&gt;.csv), so the replay colours drones by state as the live map did.
 */
public final class ProtocolStates {

    public static final String FILE = "protocol-states.csv";
    private static final String HEADER = "timeS,drone,state";

    /** A drone entered {@code state} at {@code timeS}. */
    public record Change(double timeS, String state) {
    }

    private final Map<Integer, List<Change>> byDrone = new LinkedHashMap<>();

    /** Notes drone {@code id}'s state at {@code timeS}; a state it is already in is no change. */
    public void observe(int id, double timeS, String state) {
        List<Change> changes = byDrone.computeIfAbsent(id, k -> new ArrayList<>());
        if (!state.isEmpty() && (changes.isEmpty() || !changes.get(changes.size() - 1).state().equals(state))) {
            changes.add(new Change(timeS, state));
        }
    }

    /** Per drone id, its changes in time order (a copy). */
    public Map<Integer, List<Change>> changes() {
        Map<Integer, List<Change>> m = new LinkedHashMap<>();
        byDrone.forEach((id, c) -> {
            if (!c.isEmpty()) {
                m.put(id, List.copyOf(c));
            }
        });
        return Collections.unmodifiableMap(m);
    }

    /** Writes {@code changes} into {@code dir} as protocol-states.csv (through a temporary file). */
    public static void write(Map<Integer, List<Change>> changes, Path dir) throws IOException {
        AtomicFiles.write(dir.resolve(FILE), w -> {
            w.write(HEADER + "\n");
            for (Map.Entry<Integer, List<Change>> e : changes.entrySet()) {
                for (Change c : e.getValue()) {
                    w.write(String.format(Locale.ROOT, "%.3f,%d,%s%n", c.timeS(), e.getKey(), c.state()));
                }
            }
        });
    }

    /** The protocol-states.csv of {@code dir}; none when it has none (a folder of `run`'s). */
    public static Map<Integer, List<Change>> read(Path dir) throws InputException {
        Path file = dir.resolve(FILE);
        Map<Integer, List<Change>> out = new LinkedHashMap<>();
        if (!Files.isRegularFile(file)) {
            return out;
        }
        CsvRows.read(file, names -> {
            if (!HEADER.equals(String.join(",", names))) {
                throw new InputException(file, 1, "expected the header " + HEADER);
            }
        }, (lineNo, f) -> {
            if (f.length != 3 || f[2].isEmpty()) {
                throw new InputException(file, lineNo, "expected timeS,drone,state, got '" + String.join(",", f)
                        + "'");
            }
            out.computeIfAbsent(Integer.parseInt(f[1]), k -> new ArrayList<>())
                    .add(new Change(Double.parseDouble(f[0]), f[2]));
        });
        out.values().forEach(c -> c.sort((a, b) -> Double.compare(a.timeS(), b.timeS())));
        return out;
    }
}
