package org.collisionsim.link;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.collisionsim.api.InputException;

/**
 * The ns-3 side of {@code --link ns3}: the C++ program in {@code ns3/} of the installation, built with make against
 * the system's ns-3 when its binary is missing or older than its sources, as the launcher builds the jar.
 */
public final class Ns3Program {

    /** What Debian needs for the program to build (docs/link.md). */
    public static final String PACKAGES = "libns3-dev libgsl-dev libsqlite3-dev g++ pkg-config make";

    private static final String SOURCE = "radio-lockstep.cc";
    private static final long BUILD_TIMEOUT_S = 600;

    private Ns3Program() {
    }

    /** Whether ns-3's development files are installed (pkg-config knows its wifi module). */
    public static boolean installed() {
        try {
            Process p = new ProcessBuilder("pkg-config", "--exists", "ns3-wifi")
                    .redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
            return p.waitFor(30, TimeUnit.SECONDS) && p.exitValue() == 0;
        } catch (IOException e) {
            return false; // no pkg-config: no ns-3 development files either
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return false;
        }
    }

    /**
     * The program's binary under {@code home}'s target/, built first if need be.
     *
     * @throws InputException ns-3 is not installed (naming the packages), or the sources are not there
     * @throws IOException    the build failed (with make's last line)
     */
    public static Path ready(Path home) throws InputException, IOException {
        Path sources = home.resolve("ns3");
        if (!Files.isRegularFile(sources.resolve(SOURCE))) {
            throw new InputException("--link ns3: the ns-3 program's sources are not in " + sources);
        }
        if (!installed()) {
            throw new InputException("--link ns3: ns-3 is not installed; on Debian: apt-get install " + PACKAGES);
        }
        Path out = home.resolve("target").resolve("ns3").toAbsolutePath();
        Path binary = out.resolve("radio-lockstep");
        Files.createDirectories(out);
        // Runs of a battery start at once: one builds, the others wait for its binary.
        try (FileChannel lockFile = FileChannel.open(out.resolve(".build.lock"), StandardOpenOption.CREATE,
                StandardOpenOption.WRITE); FileLock lock = lockFile.lock()) {
            if (stale(binary, sources)) {
                build(sources, out);
            }
        }
        return binary;
    }

    private static boolean stale(Path binary, Path sources) throws IOException {
        if (!Files.isExecutable(binary)) {
            return true;
        }
        long built = Files.getLastModifiedTime(binary).toMillis();
        for (String input : List.of(SOURCE, "Makefile")) {
            if (Files.getLastModifiedTime(sources.resolve(input)).toMillis() > built) {
                return true;
            }
        }
        return false;
    }

    private static void build(Path sources, Path out) throws IOException {
        Path log = out.resolve("build.log");
        Process make = new ProcessBuilder("make", "-s", "--no-print-directory", "-C", sources.toString(), "OUT=" + out)
                .redirectErrorStream(true).redirectOutput(log.toFile()).start();
        try {
            if (!make.waitFor(BUILD_TIMEOUT_S, TimeUnit.SECONDS)) {
                make.destroyForcibly();
                throw new IOException("building the ns-3 program took over " + BUILD_TIMEOUT_S + " s");
            }
        } catch (InterruptedException e) {
            make.destroyForcibly();
            Thread.currentThread().interrupt();
            throw new IOException("interrupted while building the ns-3 program", e);
        }
        if (make.exitValue() != 0) {
            List<String> lines = Files.readAllLines(log, StandardCharsets.UTF_8);
            String last = lines.isEmpty() ? "no output" : lines.get(lines.size() - 1);
            throw new IOException("building the ns-3 program failed (" + log + "): " + last);
        }
    }
}
