package org.collisionsim.api;

import java.nio.file.Path;

/**
 * Bad user input (mission, speeds, configuration files, options). Its message is the one line the user sees:
 * {@code file:line: what is wrong}; the CLI prints it and exits with code 2.
 */
public final class InputException extends Exception {

    private final Path file;
    private final int line;

    public InputException(Path file, int line, String message) {
        super(format(file, line, message));
        this.file = file;
        this.line = line;
    }

    public InputException(Path file, String message) {
        this(file, 0, message);
    }

    /** For a bad option or field that has no file. */
    public InputException(String message) {
        this(null, 0, message);
    }

    private static String format(Path file, int line, String message) {
        String text = file == null ? message : file + (line > 0 ? ":" + line : "") + ": " + message;
        return printable(text);
    }

    /**
     * The message quotes what it found in the file: control characters (a line break, a terminal escape) are
     * shown as {@code \\uXXXX}, so the message stays one harmless line whatever the file holds.
     */
    private static String printable(String text) {
        StringBuilder out = null;
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            boolean control = Character.isISOControl(c) || c == '\u2028' || c == '\u2029';
            if (control && out == null) {
                out = new StringBuilder(text.length() + 8).append(text, 0, i);
            }
            if (control) {
                out.append(String.format("\\u%04x", (int) c));
            } else if (out != null) {
                out.append(c);
            }
        }
        return out == null ? text : out.toString();
    }

    /** The file at fault, or null for an option. */
    public Path file() {
        return file;
    }

    /** 1-based line, or 0 when not known. */
    public int line() {
        return line;
    }
}
