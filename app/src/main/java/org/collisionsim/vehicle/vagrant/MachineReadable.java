package org.collisionsim.vehicle.vagrant;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;

/**
 * Vagrant's {@code --machine-readable} output: lines {@code timestamp,target,type,data...}; commas inside data are
 * written {@code %!(VAGRANT_COMMA)} and line breaks {@code \n}.
 */
final class MachineReadable {

    /** One line: target is empty for Vagrant-wide messages. */
    record Line(String target, String type, List<String> data) {
    }

    private final List<Line> lines;

    private MachineReadable(List<Line> lines) {
        this.lines = lines;
    }

    static MachineReadable parse(String output) {
        List<Line> lines = new ArrayList<>();
        for (String raw : output.split("\n")) {
            String[] fields = raw.strip().split(",", -1);
            if (fields.length < 3 || !fields[0].matches("[0-9]+")) {
                continue; // not machine-readable (a plug-in's own print)
            }
            List<String> data = Arrays.stream(fields, 3, fields.length)
                    .map(f -> f.replace("%!(VAGRANT_COMMA)", ",").replace("\\n", "\n")).toList();
            lines.add(new Line(fields[1], fields[2], data));
        }
        return new MachineReadable(lines);
    }

    /** The first data field of the first line of this type for a machine (a non-empty target). */
    Optional<String> machineValue(String type) {
        return lines.stream().filter(l -> !l.target().isEmpty() && l.type().equals(type) && !l.data().isEmpty())
                .map(l -> l.data().get(0)).findFirst();
    }

    /** Vagrant's error, as one line: its first sentence and the error's class, if the command failed. */
    Optional<String> errorExit() {
        return lines.stream().filter(l -> l.type().equals("error-exit")).findFirst().map(l -> {
            String message = l.data().size() > 1 ? l.data().get(1) : "";
            String oneLine = message.replaceAll("\\s+", " ").strip();
            int sentence = oneLine.indexOf(". ");
            String first = sentence > 0 ? oneLine.substring(0, sentence + 1) : oneLine;
            String type = l.data().isEmpty() ? "" : l.data().get(0);
            return first + (type.isEmpty() ? "" : " (" + type + ")");
        });
    }
}
