package org.collisionsim.vehicle.sitl;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.locks.LockSupport;
import java.util.stream.Stream;

/** Ends a process and every process it started. */
public final class ProcessTree {

    private static final long POLL_NANOS = Duration.ofMillis(20).toNanos();

    private ProcessTree() {
    }

    /**
     * SIGTERM to the process and its descendants, then SIGKILL to whatever outlives the grace period.
     *
     * @return true if all of them ended
     */
    public static boolean stop(Process process, Duration grace) {
        // Taken before the parent dies: its orphans would be reparented and no longer found from it.
        List<ProcessHandle> all = Stream.concat(Stream.of(process.toHandle()), process.descendants()).toList();
        all.forEach(ProcessHandle::destroy);
        if (awaitEnded(all, grace)) {
            return true;
        }
        all.stream().filter(h -> !ended(h)).forEach(ProcessHandle::destroyForcibly);
        return awaitEnded(all, grace);
    }

    private static boolean awaitEnded(List<ProcessHandle> handles, Duration timeout) {
        long deadline = System.nanoTime() + timeout.toNanos();
        while (!handles.stream().allMatch(ProcessTree::ended)) {
            if (System.nanoTime() > deadline) {
                return false;
            }
            LockSupport.parkNanos(POLL_NANOS);
        }
        return true;
    }

    /**
     * True once the process has exited. An orphan that exited stays a zombie until its new parent reaps it, and
     * ProcessHandle counts zombies as alive; in containers whose init reaps slowly that lasts long, so the
     * zombie state is read from /proc where there is one.
     */
    static boolean ended(ProcessHandle handle) {
        if (!handle.isAlive()) {
            return true;
        }
        try {
            String stat = Files.readString(Path.of("/proc", Long.toString(handle.pid()), "stat"));
            // Format: pid (command) state ...; the command may itself hold ") ".
            int close = stat.lastIndexOf(") ");
            return close >= 0 && close + 2 < stat.length() && stat.charAt(close + 2) == 'Z';
        } catch (IOException | RuntimeException e) {
            return !handle.isAlive();
        }
    }
}
