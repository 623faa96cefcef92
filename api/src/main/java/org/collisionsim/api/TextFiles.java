package org.collisionsim.api;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CoderResult;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/**
 * Reads a text file as every input reader of the simulator does (a plug-in's own files too): bounded in size, strictly
 * UTF-8, failing with an {@link InputException} that names the file and line.
 */
public final class TextFiles {

    /**
     * Largest input file read (4 MiB): missions, speeds and configuration files are kilobytes (a survey of a
     * thousand items is 300 KB), so anything larger is refused before it is parsed, which bounds the memory and
     * time any one file can take.
     */
    public static final long MAX_FILE_BYTES = 4L << 20;

    private TextFiles() {
    }

    public static void requireFile(Path file) throws InputException {
        if (!Files.exists(file)) {
            throw new InputException(file, "file not found");
        }
        if (!Files.isRegularFile(file)) {
            throw new InputException(file, "not a file");
        }
        if (!Files.isReadable(file)) {
            throw new InputException(file, "cannot be read (permission denied)");
        }
        try {
            if (Files.size(file) > MAX_FILE_BYTES) {
                throw new InputException(file, "larger than " + (MAX_FILE_BYTES >> 20)
                        + " MiB: not a mission, speeds or configuration file");
            }
        } catch (IOException e) {
            throw new InputException(file, "cannot be read: " + e.getMessage());
        }
    }

    /** The lines of a text file (UTF-8); a missing or unreadable file is one line naming it. */
    public static List<String> readLines(Path file) throws InputException {
        return readText(file).lines().toList();
    }

    /**
     * The whole text of a file, strictly UTF-8 (a byte that is not is named with its line), without a leading
     * byte-order mark. Decoded here rather than by a parser, which may print its own errors on standard error.
     */
    public static String readText(Path file) throws InputException {
        requireFile(file);
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(file);
        } catch (IOException e) {
            throw new InputException(file, "cannot be read: " + e.getMessage());
        }
        ByteBuffer in = ByteBuffer.wrap(bytes);
        CharBuffer out = CharBuffer.allocate(bytes.length);
        CoderResult r = StandardCharsets.UTF_8.newDecoder().decode(in, out, true);
        if (r.isError()) {
            int line = 1;
            for (int i = 0; i < in.position(); i++) {
                line += bytes[i] == '\n' ? 1 : 0;
            }
            throw new InputException(file, line, "not UTF-8 text");
        }
        String text = out.flip().toString();
        return text.startsWith("\uFEFF") ? text.substring(1) : text;
    }
}
