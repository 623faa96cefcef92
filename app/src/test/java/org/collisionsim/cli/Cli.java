package org.collisionsim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

/** Runs the command line in-process, keeping what picocli and the error handlers print. */
final class Cli {

    static final Path THESIS = Path.of("missions", "thesis");
    /** As in the experiment tests: whole flights run one at a time. */
    static final String ONE_FLIGHT_AT_A_TIME = "collisionsim-emulated-flights";
    /** As in the experiment tests: fast, yet safe from the simulated-time timeouts on a loaded machine. */
    static final String SPEEDUP = "15";

    /** One command line's exit code and its standard error. */
    record Result(int exit, String err) {
        List<String> errLines() {
            return err.lines().toList();
        }
    }

    private Cli() {
    }

    static Result execute(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int exit;
        try (PrintWriter o = new PrintWriter(out, true); PrintWriter e = new PrintWriter(err, true)) {
            exit = Main.execute(o, e, args);
        }
        return new Result(exit, err.toString());
    }

    /** A copy of a thesis scenario folder, to run or to spoil. */
    static Path copyScenario(String name, Path into) throws IOException {
        return copyScenario(THESIS.resolve(name), into);
    }

    /** A copy of any scenario folder, under its own name in {@code into}. */
    static Path copyScenario(Path scenario, Path into) throws IOException {
        Path target = into.resolve(scenario.getFileName().toString());
        Files.createDirectories(target);
        try (Stream<Path> files = Files.list(scenario)) {
            for (Path f : files.toList()) {
                Files.copy(f, target.resolve(f.getFileName()));
            }
        }
        return target;
    }

    /**
     * A protocol configuration with the Broker on any free port, so runs can share the machine, and the collision
     * check every 0.1 s: at the default 0.5 s a head-on pass (20 m/s closing, 0.5 s within 5 m) can fall between
     * two checks.
     */
    static Path protocolConfig(Path dir) throws IOException {
        Path file = dir.resolve("protocol.properties");
        Files.writeString(file, "collision.checkPeriodMs = 100\n");
        return file;
    }
}
