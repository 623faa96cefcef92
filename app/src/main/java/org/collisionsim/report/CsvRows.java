package org.collisionsim.report;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import org.collisionsim.api.InputException;

/**
 * Reads a CSV of a results folder back: its header, then every non-blank line split at its commas, streamed (a
 * long run's track is larger than the input files' limit). A number that does not parse is one line naming the
 * file and the line.
 */
final class CsvRows {

    interface Header {
        void accept(List<String> names) throws InputException;
    }

    interface Row {
        void accept(int lineNo, String[] fields) throws InputException;
    }

    private CsvRows() {
    }

    static void read(Path file, Header header, Row row) throws InputException {
        try (BufferedReader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            String first = in.readLine();
            header.accept(first == null ? List.of() : Arrays.asList(first.strip().split(",")));
            int lineNo = 1;
            for (String line = in.readLine(); line != null; line = in.readLine()) {
                lineNo++;
                if (line.isBlank()) {
                    continue;
                }
                try {
                    row.accept(lineNo, line.strip().split(",", -1));
                } catch (NumberFormatException e) {
                    throw new InputException(file, lineNo, "not a number: " + e.getMessage());
                }
            }
        } catch (IOException e) {
            throw new InputException(file, "cannot read: " + e.getMessage());
        }
    }
}
