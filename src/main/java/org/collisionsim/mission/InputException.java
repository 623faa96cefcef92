package org.collisionsim.mission;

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
        if (file == null) {
            return message;
        }
        return file + (line > 0 ? ":" + line : "") + ": " + message;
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
