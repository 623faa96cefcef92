package org.collisionsim.vehicle;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import org.collisionsim.api.InputException;

/** Finds an external program (vagrant, mavproxy.py) as a shell would, so a missing one is bad input up front. */
public final class Executables {

    private Executables() {
    }

    /**
     * @param nameOrPath a bare name, looked up on {@code path}, or a path (it holds a slash)
     * @param option     the option that names it, for the error line
     * @param path       the PATH variable ({@code System.getenv("PATH")} in production)
     * @param hint       how to get the program
     * @return the executable's absolute path
     */
    public static Path find(String nameOrPath, String option, String path, String hint) throws InputException {
        try {
            if (nameOrPath.contains("/")) {
                Path p = Path.of(nameOrPath);
                if (Files.isRegularFile(p) && Files.isExecutable(p)) {
                    return p.toAbsolutePath();
                }
                throw new InputException(option + ": " + nameOrPath + " is not an executable file");
            }
            for (String dir : (path == null ? "" : path).split(File.pathSeparator)) {
                Path p = Path.of(dir.isEmpty() ? "." : dir, nameOrPath);
                if (Files.isRegularFile(p) && Files.isExecutable(p)) {
                    return p.toAbsolutePath();
                }
            }
        } catch (InvalidPathException e) {
            throw new InputException(option + ": not a valid path: " + nameOrPath);
        }
        throw new InputException(option + ": " + nameOrPath + " not found on the PATH (" + hint + ")");
    }
}
