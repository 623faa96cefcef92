package org.collisionsim.link;

import java.io.BufferedReader;
import java.io.BufferedWriter;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStreamWriter;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

/**
 * A {@link Channel} that is an ns-3 802.11a network in another process, in lockstep: it runs only when told to
 * advance, so its answers depend on the commands alone (the line protocol: docs/link.md, "ns3"). The process is
 * ended on {@link #close}, on any protocol failure, and by a shutdown hook if the JVM exits first.
 */
public final class Ns3Process implements Channel {

    private static final long QUIT_WAIT_S = 5;

    private final Process process;
    private final Path errors;
    private final BufferedWriter commands;
    private final BufferedReader answers;
    private final Thread hook;
    private final int nodes;
    private final double[][] placedAt;
    private long advancedNanos;
    /** Whether commands went out since the last advance: without any, advancing to the same instant is a no-op. */
    private boolean dirty = true;
    private boolean closed;

    private Ns3Process(Process process, int nodes, Path errors) {
        this.process = process;
        this.errors = errors;
        this.nodes = nodes;
        this.commands = new BufferedWriter(new OutputStreamWriter(process.getOutputStream(), StandardCharsets.UTF_8));
        this.answers = new BufferedReader(new InputStreamReader(process.getInputStream(), StandardCharsets.UTF_8));
        this.placedAt = new double[nodes][];
        this.hook = new Thread(process::destroyForcibly, "ns3-stop");
        Runtime.getRuntime().addShutdownHook(hook);
    }

    /**
     * Starts {@code binary} with {@code settings} for {@code nodes} nodes; ns-3's RngSeedManager gets
     * {@code ns3Seed} (1 .. 2³²−1) and {@code ns3Run}.
     *
     * @throws IOException the process did not start, or refused the settings (its one line)
     */
    public static Ns3Process start(Path binary, Map<String, String> settings, int nodes, long ns3Seed, long ns3Run)
            throws IOException {
        // ns-3 reports its own faults (an NS_FATAL_ERROR, an assertion) on stderr: kept to explain an early end
        Path errors = Files.createTempFile(binary.getParent(), "stderr-", ".txt");
        Process p = new ProcessBuilder(binary.toString()).redirectError(errors.toFile()).start();
        Ns3Process ns3 = new Ns3Process(p, nodes, errors);
        StringBuilder init = new StringBuilder("init nodes=").append(nodes).append(" seed=").append(ns3Seed)
                .append(" run=").append(ns3Run);
        settings.forEach((k, v) -> init.append(' ').append(k).append('=').append(v));
        try {
            ns3.send(init.toString());
            ns3.flush();
            String ready = ns3.answer();
            if (!ready.equals("ready " + nodes)) {
                throw new IOException("ns-3: " + ready);
            }
        } catch (IOException | RuntimeException e) {
            ns3.close();
            throw e;
        }
        return ns3;
    }

    @Override
    public void place(int node, double xM, double yM, double zM) {
        double[] at = placedAt[node];
        if (at != null && at[0] == xM && at[1] == yM && at[2] == zM) {
            return; // ns-3 keeps the node where it was
        }
        placedAt[node] = new double[] {xM, yM, zM};
        command("pos " + node + " " + xM + " " + yM + " " + zM);
    }

    @Override
    public void transmit(int node, long frameId, int sizeBytes) {
        command("tx " + node + " " + sizeBytes + " " + frameId);
    }

    @Override
    public List<Reception> advance(long nowNanos) {
        if (nowNanos == advancedNanos && !dirty) {
            return List.of();
        }
        List<Reception> out = new ArrayList<>();
        try {
            send("advance " + nowNanos);
            flush();
            for (String line = answer(); !line.startsWith("ok "); line = answer()) {
                out.add(reception(line));
            }
        } catch (IOException e) {
            throw failed(e);
        }
        advancedNanos = nowNanos;
        dirty = false;
        return out;
    }

    @Override
    public List<ChannelCounters> counters() {
        List<ChannelCounters> out = new ArrayList<>(nodes);
        List<long[]> raw = new ArrayList<>(nodes);
        long sentByAll = 0;
        try {
            send("stats");
            flush();
            for (String line = answer(); !line.startsWith("ok "); line = answer()) {
                long[] c = counts(line);
                raw.add(c);
                sentByAll += c[1];
            }
        } catch (IOException e) {
            throw failed(e);
        }
        // node i sent s received r collided c undecoded u backoffs b backoffSlots bs macDropped m
        for (long[] c : raw) {
            long fromOthers = sentByAll - c[1];
            long lostByPropagation = fromOthers - c[2] - c[3]; // undecoded, or too weak to be detected at all
            // every transmission is followed by a backoff, and one is drawn at start: the others are deferrals
            long deferred = Math.max(0, c[5] - c[1] - 1);
            out.add(new ChannelCounters((int) c[0], c[1], c[2], lostByPropagation, c[3], deferred));
        }
        return out;
    }

    @Override
    public synchronized void close() {
        if (closed) {
            return;
        }
        closed = true;
        try {
            commands.write("quit\n");
            commands.close();
        } catch (IOException e) {
            // it is gone already: nothing to tell it
        }
        try {
            if (!process.waitFor(QUIT_WAIT_S, TimeUnit.SECONDS)) {
                process.destroyForcibly().waitFor(QUIT_WAIT_S, TimeUnit.SECONDS);
            }
        } catch (InterruptedException e) {
            process.destroyForcibly();
            Thread.currentThread().interrupt();
        }
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException e) {
            // the JVM is shutting down: the hook runs anyway, harmlessly
        }
        try {
            Files.deleteIfExists(errors);
        } catch (IOException e) {
            // a leftover file in target/ns3/ is harmless
        }
    }

    private void command(String line) {
        try {
            send(line);
        } catch (IOException e) {
            throw failed(e);
        }
        dirty = true;
    }

    private void send(String line) throws IOException {
        commands.write(line);
        commands.write('\n');
    }

    private void flush() throws IOException {
        commands.flush();
    }

    private String answer() throws IOException {
        String line = answers.readLine();
        if (line == null) {
            throw new IOException("ns-3 ended unexpectedly (exit " + exitCode() + ")" + lastError());
        }
        if (line.startsWith("error ")) {
            throw new IOException("ns-3: " + line.substring(6));
        }
        return line;
    }

    private String exitCode() {
        try {
            return process.waitFor(QUIT_WAIT_S, TimeUnit.SECONDS) ? Integer.toString(process.exitValue()) : "none";
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return "none";
        }
    }

    /** The last line ns-3 wrote on stderr, as ": line", or nothing. */
    private String lastError() {
        try {
            List<String> lines = Files.readAllLines(errors, StandardCharsets.UTF_8);
            return lines.isEmpty() ? "" : ": " + lines.get(lines.size() - 1);
        } catch (IOException e) {
            return "";
        }
    }

    private UncheckedIOException failed(IOException e) {
        close();
        return new UncheckedIOException(e);
    }

    /** {@code rx receiver payloadId timeNs powerDbm snrDb} */
    private static Reception reception(String line) throws IOException {
        String[] w = line.split(" ");
        if (w.length != 6 || !w[0].equals("rx")) {
            throw new IOException("ns-3: unexpected answer '" + line + "'");
        }
        try {
            return new Reception(Integer.parseInt(w[1]), Long.parseLong(w[2]), Long.parseLong(w[3]),
                    Double.parseDouble(w[4]), Double.parseDouble(w[5]));
        } catch (NumberFormatException e) {
            throw new IOException("ns-3: unexpected answer '" + line + "'", e);
        }
    }

    /** The numbers of a {@code node} line: node, then the value after each name. */
    private static long[] counts(String line) throws IOException {
        String[] w = line.split(" ");
        if (w.length != 16 || !w[0].equals("node")) {
            throw new IOException("ns-3: unexpected answer '" + line + "'");
        }
        long[] c = new long[8];
        try {
            c[0] = Long.parseLong(w[1]);
            for (int i = 1; i < 8; i++) {
                c[i] = Long.parseLong(w[2 * i + 1]);
            }
        } catch (NumberFormatException e) {
            throw new IOException("ns-3: unexpected answer '" + line + "'", e);
        }
        return c;
    }
}
