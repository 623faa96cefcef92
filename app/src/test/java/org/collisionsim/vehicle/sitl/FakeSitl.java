package org.collisionsim.vehicle.sitl;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.time.Duration;
import org.collisionsim.api.InputException;

/**
 * Writes stand-in "arducopter" scripts: real processes that record their arguments and working folder, print
 * to stdout and stderr, start a child (to check that descendants are ended) and, like SITL, listen on TCP
 * 5760+10n.
 */
final class FakeSitl {

    /** What the script does once it has recorded itself (and started its child, if it has one). */
    enum Behaviour {
        /** Listen until killed. */
        LISTEN(true, "exec " + listener("time.sleep(1000)")),
        /**
         * Listen, then exit with code 3 once a file named exit-now appears in its working folder. No child: once
         * a process has exited, the children it leaves are orphans nobody can find from it.
         */
        EXIT_ON_REQUEST(false, "exec " + listener(
                "import os\nwhile not os.path.exists('exit-now'): time.sleep(0.02)\nsys.exit(3)")),
        /** Listen, ignoring SIGTERM (so only SIGKILL ends it, and its child). */
        IGNORE_TERM(true, "trap '' TERM\nexec " + listener("time.sleep(1000)")),
        /** Never listen. */
        SILENT(true, "exec sleep 1000"),
        /** Exit at once with code 7. */
        EXIT_AT_ONCE(false, "exit 7");

        private final boolean child;
        private final String tail;

        Behaviour(boolean child, String tail) {
            this.child = child;
            this.tail = tail;
        }
    }

    private FakeSitl() {
    }

    private static String listener(String then) {
        return "python3 -c \"$(cat <<'PY'\n"
                + "import socket, sys, time\n"
                + "s = socket.socket()\n"
                + "s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)\n"
                + "s.bind(('127.0.0.1', int(sys.argv[1])))\n"
                + "s.listen()\n"
                + then + "\n"
                + "PY\n"
                + ")\" \"$port\"";
    }

    static Path write(Path dir, Behaviour behaviour) throws IOException {
        Path script = dir.resolve("arducopter");
        String text = "#!/bin/bash\n"
                + "printf '%s\\n' \"$@\" > args.txt\n"
                + "pwd > cwd.txt\n"
                + "echo 'fake sitl on stdout'\n"
                + "echo 'fake sitl on stderr' >&2\n"
                + "while [ $# -gt 0 ]; do if [ \"$1\" = -I ]; then inst=$2; fi; shift; done\n"
                + "port=$((5760 + 10 * inst))\n"
                + (behaviour.child ? "sleep 1000 &\necho $! > child.pid\n" : "")
                + behaviour.tail + "\n";
        Files.writeString(script, text);
        Files.setPosixFilePermissions(script, PosixFilePermissions.fromString("rwx------"));
        return script;
    }

    /** A backend around a fake binary, with short timeouts, reserving instances machine-wide like production. */
    static SitlBackend backend(Path binary, Path workRoot, Duration startTimeout) throws InputException {
        return new SitlBackend(SitlBackend.settings(binary, Path.of("config/sitl-defaults.param"), workRoot, 10,
                startTimeout, Duration.ofMillis(500)), SitlInstances.machineWide());
    }
}
