package org.collisionsim.vehicle.sitl;

import java.nio.file.Files;
import java.nio.file.Path;
import org.collisionsim.api.InputException;
import org.collisionsim.vehicle.Executables;
import org.junit.jupiter.api.Assumptions;

/** For the tests tagged "sitl": the real ArduCopter SITL binary of ARDUCOPTER_BIN, or the test is skipped. */
public final class RealSitl {

    private RealSitl() {
    }

    public static Path binaryOrSkip() {
        String bin = System.getenv(SitlBinary.ENV);
        Assumptions.assumeTrue(bin != null && Files.isExecutable(Path.of(bin)),
                "set ARDUCOPTER_BIN to an ArduCopter SITL binary to run this test");
        return Path.of(bin);
    }

    /** MAVProxy's executable on the PATH (.ci/run installs it with pip), or the test is skipped. */
    public static Path mavproxyOrSkip() {
        try {
            return Executables.find("mavproxy.py", "mavproxy.py", System.getenv("PATH"), "pip install MAVProxy");
        } catch (InputException e) {
            Assumptions.abort(e.getMessage());
            throw new IllegalStateException(e);
        }
    }
}
