package org.collisionsim.vehicle.sitl;

import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.Map;
import org.collisionsim.api.InputException;

/** Finds the ArduCopter SITL executable from the {@code --sitl-bin} option or the ARDUCOPTER_BIN variable. */
public final class SitlBinary {

    /** The environment variable naming the binary when the option is absent. */
    public static final String ENV = "ARDUCOPTER_BIN";

    private SitlBinary() {
    }

    /**
     * @param option the {@code --sitl-bin} value, or null when not given (it wins over the environment)
     * @param env    the process environment ({@code System.getenv()} in production)
     * @return the binary, checked to be an executable regular file
     */
    public static Path resolve(String option, Map<String, String> env) throws InputException {
        String given = option != null && !option.isBlank() ? option : env.get(ENV);
        if (given == null || given.isBlank()) {
            throw new InputException("the sitl backend needs an ArduCopter SITL binary: give --sitl-bin PATH"
                    + " or set " + ENV + " (see docs/sitl.md)");
        }
        try {
            return check(Path.of(given));
        } catch (InvalidPathException e) {
            throw new InputException("not a valid path for the SITL binary: " + given);
        }
    }

    /** The binary itself, checked: exists, is a regular file, may be executed. */
    public static Path check(Path binary) throws InputException {
        if (!Files.exists(binary)) {
            throw new InputException(binary, "SITL binary not found");
        }
        if (!Files.isRegularFile(binary)) {
            throw new InputException(binary, "SITL binary is not a regular file");
        }
        if (!Files.isExecutable(binary)) {
            throw new InputException(binary, "SITL binary is not executable (chmod +x it)");
        }
        return binary.toAbsolutePath();
    }
}
