package org.collisionsim.cli;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * What the tests of docs/protocols.md's tutorials share: the commands run in-process and print as a terminal shows
 * them, and the fenced blocks of the page.
 */
final class Tutorials {

    static final Path DOC = Path.of("docs", "protocols.md");

    /** A command's exit code, standard output and errors. */
    record Out(int exit, String out, String err) {
    }

    private Tutorials() {
    }

    /** The command's exit code, standard output (where the commands print, as a terminal shows) and errors. */
    static Out run(String... args) {
        StringWriter err = new StringWriter();
        ByteArrayOutputStream buffer = new ByteArrayOutputStream();
        int exit;
        synchronized (System.class) {
            PrintStream stdout = System.out;
            System.setOut(new PrintStream(buffer, true, StandardCharsets.UTF_8));
            try (PrintWriter o = new PrintWriter(System.out, true); PrintWriter e = new PrintWriter(err, true)) {
                exit = Main.execute(o, e, args);
            } finally {
                System.setOut(stdout);
            }
        }
        return new Out(exit, buffer.toString(StandardCharsets.UTF_8), err.toString());
    }

    /** The lines {@code protocols} printed of the plug-in {@code name}: its own line and its parameters'. */
    static String listing(String printed, String name) {
        List<String> lines = new ArrayList<>();
        boolean in = false;
        for (String line : printed.lines().toList()) {
            in = line.startsWith(name + " - ") || in && line.startsWith("    ");
            if (in) {
                lines.add(line);
            }
        }
        return String.join("\n", lines) + "\n";
    }

    /** The fenced block of the given language ("" for none) whose text contains {@code marker}. */
    static String block(String doc, String language, String marker) {
        String lang = null;
        StringBuilder text = new StringBuilder();
        for (String line : doc.split("\n", -1)) {
            if (line.startsWith("```")) {
                if (lang == null) {
                    lang = line.substring(3).strip();
                    text.setLength(0);
                } else {
                    if (lang.equals(language) && text.indexOf(marker) >= 0) {
                        return text.toString();
                    }
                    lang = null;
                }
            } else if (lang != null) {
                text.append(line).append('\n');
            }
        }
        throw new AssertionError("no ```" + language + " block with '" + marker + "' in " + DOC);
    }
}
