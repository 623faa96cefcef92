package org.collisionsim.report;

import java.nio.file.Path;

/**
 * How a path is written into results and logs: never the developer's absolute path (which names the user and the
 * machine's layout). A path under the working folder is written relative to it, one under the home folder as
 * {@code ~/...}; a relative path stays as the user typed it.
 */
public final class ReportPaths {

    private ReportPaths() {
    }

    public static String shown(Path path) {
        return shown(path, Path.of("").toAbsolutePath(), Path.of(System.getProperty("user.home")));
    }

    static String shown(Path path, Path workingDir, Path home) {
        if (!path.isAbsolute()) {
            return path.toString();
        }
        Path p = path.normalize();
        if (p.startsWith(workingDir)) {
            Path rel = workingDir.relativize(p);
            return rel.toString().isEmpty() ? "." : rel.toString();
        }
        if (p.startsWith(home)) {
            return "~/" + home.relativize(p);
        }
        return p.getFileName() == null ? p.toString() : "…/" + p.getFileName();
    }
}
