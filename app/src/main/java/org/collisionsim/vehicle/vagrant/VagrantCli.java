package org.collisionsim.vehicle.vagrant;

import java.io.IOException;
import java.io.InterruptedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.collisionsim.vehicle.sitl.ProcessTree;

/**
 * Runs the vagrant executable in one VM folder, each command bounded by a timeout, its output appended to the
 * drone's log, and reads the answer: the machine state, Vagrant's error, the SSH configuration.
 */
final class VagrantCli {

    private static final Duration STOP_GRACE = Duration.ofSeconds(5);

    /** A command's exit code and what it printed. */
    record Result(int exitCode, String output) {
        boolean ok() {
            return exitCode == 0;
        }
    }

    private final String executable;
    private final Path folder;
    private final Path log;

    VagrantCli(String executable, Path folder, Path log) {
        this.executable = executable;
        this.folder = folder;
        this.log = log;
    }

    Path folder() {
        return folder;
    }

    /** The machine's state (running, poweroff, shutoff, not_created, ...). */
    String status(Duration timeout) throws IOException {
        Result r = run(timeout, "status", "--machine-readable");
        MachineReadable out = MachineReadable.parse(r.output());
        if (!r.ok()) {
            throw new VagrantException(folder, "vagrant status", failure(r, out));
        }
        return out.machineValue("state").orElseThrow(() -> new VagrantException(folder, "vagrant status",
                "no machine state in its output (see " + log + ")"));
    }

    void up(Duration timeout) throws IOException {
        expectSuccess("vagrant up", run(timeout, "up", "--machine-readable"));
    }

    void halt(Duration timeout) throws IOException {
        expectSuccess("vagrant halt", run(timeout, "halt", "--machine-readable"));
    }

    SshTarget sshConfig(Duration timeout) throws IOException {
        // Plain: ssh-config's machine-readable form splits the configuration over ui lines.
        Result r = run(timeout, "ssh-config");
        if (!r.ok()) {
            throw new VagrantException(folder, "vagrant ssh-config", failure(r, MachineReadable.parse(r.output())));
        }
        return SshTarget.parse(r.output()).orElseThrow(() -> new VagrantException(folder, "vagrant ssh-config",
                "no HostName, User and IdentityFile in its output (see " + log + ")"));
    }

    private void expectSuccess(String what, Result r) throws VagrantException {
        if (!r.ok()) {
            throw new VagrantException(folder, what, failure(r, MachineReadable.parse(r.output())));
        }
    }

    private String failure(Result r, MachineReadable out) {
        return out.errorExit().orElse("exit code " + r.exitCode() + " (see " + log + ")");
    }

    /** Runs {@code vagrant ARGS} in the folder; a command still running at the timeout is ended with its children. */
    Result run(Duration timeout, String... args) throws IOException {
        List<String> command = new ArrayList<>();
        command.add(executable);
        command.addAll(List.of(args));
        Path capture = Files.createTempFile("collisionsim-vagrant", ".out");
        try {
            ProcessBuilder pb = new ProcessBuilder(command).directory(folder.toFile()).redirectErrorStream(true)
                    .redirectOutput(capture.toFile()).redirectInput(ProcessBuilder.Redirect.from(nullDevice()));
            // Vagrant would otherwise ask its servers for a newer version at each command.
            pb.environment().put("VAGRANT_CHECKPOINT_DISABLE", "1");
            Process process;
            try {
                process = pb.start();
            } catch (IOException e) {
                throw new VagrantException(folder, "vagrant " + args[0], "cannot run " + executable + ": "
                        + e.getMessage());
            }
            boolean finished;
            try {
                finished = process.waitFor(timeout.toMillis(), TimeUnit.MILLISECONDS);
            } catch (InterruptedException e) {
                ProcessTree.stop(process, STOP_GRACE);
                Thread.currentThread().interrupt();
                throw new InterruptedIOException("vagrant " + args[0] + " in " + folder + " interrupted");
            }
            if (!finished) {
                ProcessTree.stop(process, STOP_GRACE);
            }
            String output = Files.readString(capture, StandardCharsets.UTF_8);
            appendLog(String.join(" ", command), output, finished ? Integer.toString(process.exitValue()) : "timeout");
            if (!finished) {
                throw new VagrantException(folder, "vagrant " + args[0], "did not finish within "
                        + timeout.toSeconds() + " s (see " + log + ")");
            }
            return new Result(process.exitValue(), output);
        } finally {
            Files.deleteIfExists(capture);
        }
    }

    private void appendLog(String command, String output, String exit) throws IOException {
        Files.createDirectories(log.toAbsolutePath().getParent());
        Files.writeString(log, "== " + Instant.now() + " " + command + " (in " + folder + ")\n" + output
                        + (output.endsWith("\n") || output.isEmpty() ? "" : "\n") + "== exit " + exit + "\n",
                StandardCharsets.UTF_8, StandardOpenOption.CREATE, StandardOpenOption.APPEND);
    }

    private static java.io.File nullDevice() {
        return new java.io.File(System.getProperty("os.name").startsWith("Windows") ? "NUL" : "/dev/null");
    }
}
