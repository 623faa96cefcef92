package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.math.BigInteger;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import java.util.stream.Stream;

/**
 * The command line as a real child process (its own JVM, as a user starts it), with what the operating system
 * says about it: its sockets' bound addresses from /proc/net, its signals, the processes left behind.
 */
final class ChildCli implements AutoCloseable {

    /** A socket of the child: protocol (udp, tcp), local address and port as the kernel shows them. */
    record BoundSocket(String protocol, String address, int port) {
    }

    private final Process process;
    private final Path log;

    private ChildCli(Process process, Path log) {
        this.process = process;
        this.log = log;
    }

    /** Starts {@code collisionsim args...} in the project folder; its output goes to {@code log}. */
    static ChildCli start(Path log, String... args) throws IOException {
        return start(log, Map.of(), args);
    }

    /** As {@link #start(Path, String...)}, with {@code environment} over this process's environment. */
    static ChildCli start(Path log, Map<String, String> environment, String... args) throws IOException {
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java")
                .toString(), "-cp", System.getProperty("java.class.path"), Main.class.getName()));
        command.addAll(List.of(args));
        ProcessBuilder builder = new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(log.toFile());
        builder.environment().putAll(environment);
        return new ChildCli(builder.start(), log);
    }

    Process process() {
        return process;
    }

    String output() {
        try {
            return Files.readString(log);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Waits (polling, with a deadline) until the output holds {@code text}. */
    void awaitOutput(String text, long seconds) {
        await("output '" + text + "'", seconds, () -> output().contains(text));
    }

    void await(String what, long seconds, BooleanSupplier condition) {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(seconds);
        while (!condition.getAsBoolean()) {
            assertThat(process.isAlive() || condition.getAsBoolean()).as("child exited before " + what + ":\n"
                    + output()).isTrue();
            assertThat(System.nanoTime()).as("waiting for " + what + ":\n" + output()).isLessThan(deadline);
            try {
                Thread.sleep(50); // polling interval of the deadline loop
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException(e);
            }
        }
    }

    int waitFor(long seconds) throws InterruptedException {
        assertThat(process.waitFor(seconds, TimeUnit.SECONDS)).as("child ended within %d s:\n%s", seconds,
                output()).isTrue();
        return process.exitValue();
    }

    /** The child's Internet sockets now: its fds' socket inodes looked up in /proc/net/{udp,tcp}{,6}. */
    Set<BoundSocket> sockets() {
        Set<String> inodes = new HashSet<>();
        try (Stream<Path> fds = Files.list(Path.of("/proc", Long.toString(process.pid()), "fd"))) {
            for (Path fd : fds.toList()) {
                try {
                    String target = Files.readSymbolicLink(fd).toString();
                    if (target.startsWith("socket:[")) {
                        inodes.add(target.substring(8, target.length() - 1));
                    }
                } catch (IOException gone) {
                    // closed between the listing and the read
                }
            }
        } catch (IOException exited) {
            return Set.of();
        }
        Set<BoundSocket> out = new HashSet<>();
        for (String table : List.of("udp", "udp6", "tcp", "tcp6")) {
            List<String> lines;
            try {
                lines = Files.readAllLines(Path.of("/proc/net", table));
            } catch (IOException e) {
                continue; // no IPv6 on this machine
            }
            for (String line : lines.subList(1, lines.size())) {
                String[] f = line.trim().split("\\s+");
                if (inodes.contains(f[9])) {
                    String[] local = f[1].split(":");
                    out.add(new BoundSocket(table.replace("6", ""), address(local[0]),
                            Integer.parseInt(local[1], 16)));
                }
            }
        }
        return out;
    }

    /** /proc/net's hex address: IPv4 as one little-endian word, IPv6 as four. */
    private static String address(String hex) {
        byte[] b = new byte[hex.length() / 2];
        for (int word = 0; word < b.length / 4; word++) {
            for (int i = 0; i < 4; i++) {
                b[word * 4 + i] = (byte) Integer.parseInt(hex.substring(word * 8 + (3 - i) * 2, word * 8 + (4 - i) * 2),
                        16);
            }
        }
        if (b.length == 4) {
            return (b[0] & 0xFF) + "." + (b[1] & 0xFF) + "." + (b[2] & 0xFF) + "." + (b[3] & 0xFF);
        }
        if (new BigInteger(1, b).equals(BigInteger.ONE)) {
            return "::1";
        }
        boolean mapped = true;
        for (int i = 0; i < 10; i++) {
            mapped &= b[i] == 0;
        }
        if (mapped && b[10] == (byte) 0xFF && b[11] == (byte) 0xFF) {
            return "::ffff:" + (b[12] & 0xFF) + "." + (b[13] & 0xFF) + "." + (b[14] & 0xFF) + "." + (b[15] & 0xFF);
        }
        return new BigInteger(1, b).toString(16);
    }

    @Override
    public void close() {
        process.destroyForcibly();
    }
}
