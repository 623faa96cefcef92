package org.collisionsim;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/** Busy-looping processes for the tests that must hold under load: the shared machine's other work, made worse. */
public final class CpuHogs implements AutoCloseable {

    private final List<Process> hogs = new ArrayList<>();

    /** {@code count} processes, each pinned to one of the JVM's cores where taskset is there to pin it. */
    public CpuHogs(int count) throws IOException {
        boolean taskset = Files.isExecutable(Path.of("/usr/bin/taskset"));
        int cores = Runtime.getRuntime().availableProcessors();
        for (int i = 0; i < count; i++) {
            List<String> cmd = new ArrayList<>();
            if (taskset) {
                cmd.addAll(List.of("taskset", "-c", Integer.toString(i % cores)));
            }
            cmd.addAll(List.of("sh", "-c", "while :; do :; done"));
            hogs.add(new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD)
                    .start());
        }
    }

    @Override
    public void close() {
        hogs.forEach(Process::destroyForcibly);
    }
}
