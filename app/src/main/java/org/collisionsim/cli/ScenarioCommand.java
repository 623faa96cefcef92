package org.collisionsim.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.InputException;
import org.collisionsim.mission.RandomScenario;
import org.collisionsim.mission.ScenarioWriter;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code collisionsim scenario random}: writes a generated encounter as a normal scenario folder. */
@Command(name = "scenario", mixinStandardHelpOptions = true,
        description = "Make scenario folders.", subcommands = ScenarioCommand.Random.class)
final class ScenarioCommand implements Runnable {

    @picocli.CommandLine.Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }

    @Command(name = "random", mixinStandardHelpOptions = true,
            description = "N straight routes with random headings and speeds through a common area, reaching it "
                    + "within a time window of each other; written as mission.kml + speeds.txt.")
    static final class Random implements Callable<Integer> {

        @Option(names = "--drones", paramLabel = "N", required = true, description = "How many drones.")
        int drones;

        @Option(names = "--seed", paramLabel = "S", defaultValue = "1", description = "Seed (default 1).")
        long seed;

        @Option(names = "--out", paramLabel = "DIR", required = true, description = "The scenario folder to write.")
        Path out;

        @Option(names = "--center", paramLabel = "lat,lon", defaultValue = "39.48,-0.341",
                description = "Centre of the common area (default ${DEFAULT-VALUE}, the thesis' area).")
        String center;

        @Option(names = "--area-m", paramLabel = "M", defaultValue = "100",
                description = "Diameter of the common area every route crosses (default ${DEFAULT-VALUE} m).")
        double areaM;

        @Option(names = "--route-m", paramLabel = "M", defaultValue = "600",
                description = "Distance the fastest drone flies to the common area (default ${DEFAULT-VALUE} m); "
                        + "each route goes as far again past it.")
        double routeM;

        @Option(names = "--speed", paramLabel = "MIN..MAX", defaultValue = "5..10",
                description = "Range of mission speeds, m/s (default ${DEFAULT-VALUE}).")
        String speed;

        @Option(names = "--window-s", paramLabel = "S", defaultValue = "0",
                description = "Arrival times at the common area spread over this window (default 0: all at once).")
        double windowS;

        @Option(names = "--min-start-separation-m", paramLabel = "M", defaultValue = "30",
                description = "Starting points at least this far apart (default ${DEFAULT-VALUE} m).")
        double minStartM;

        @Override
        public Integer call() throws Exception {
            if (drones < 1 || drones > 250) {
                throw new InputException("--drones: must be 1..250, got " + drones);
            }
            GeoPoint c = parseCenter(center);
            double[] speeds = parseRange(speed);
            positive("--area-m", areaM, true);
            positive("--route-m", routeM, false);
            positive("--window-s", windowS, true);
            positive("--min-start-separation-m", minStartM, true);
            if (Files.exists(out) && !Files.isDirectory(out)) {
                throw new InputException("--out: " + out + " exists and is not a folder");
            }
            RandomScenario generator = new RandomScenario(drones, c, areaM, routeM, speeds[0], speeds[1], windowS,
                    minStartM, seed);
            List<RandomScenario.Route> routes;
            try {
                routes = generator.generate();
            } catch (IllegalArgumentException e) {
                throw new InputException("--drones: " + e.getMessage());
            }
            List<ScenarioWriter.DronePath> paths = new ArrayList<>();
            for (RandomScenario.Route r : routes) {
                paths.add(new ScenarioWriter.DronePath(List.of(r.start(), r.end()), r.speedMps(),
                        String.format(Locale.ROOT, "heading %.1f degrees, %.2f m/s, at the common area after %.1f s",
                                r.headingDeg(), r.speedMps(), r.arrivalS())));
            }
            new ScenarioWriter().write(out, out.getFileName().toString(), generator.describe(), paths);
            System.out.println("collisionsim: wrote " + drones + " routes to " + out);
            return 0;
        }

        private static GeoPoint parseCenter(String s) throws InputException {
            String[] p = s.split(",");
            try {
                if (p.length == 2) {
                    return new GeoPoint(Double.parseDouble(p[0].strip()), Double.parseDouble(p[1].strip()), 0);
                }
            } catch (IllegalArgumentException e) {
                // reported below
            }
            throw new InputException("--center: expected lat,lon in degrees, got '" + s + "'");
        }

        private static double[] parseRange(String s) throws InputException {
            String[] p = s.split("\\.\\.");
            try {
                if (p.length == 2) {
                    double lo = Double.parseDouble(p[0].strip());
                    double hi = Double.parseDouble(p[1].strip());
                    if (lo > 0 && hi >= lo && hi <= 30) {
                        return new double[] {lo, hi};
                    }
                }
            } catch (NumberFormatException e) {
                // reported below
            }
            throw new InputException("--speed: expected MIN..MAX m/s with 0 < MIN <= MAX <= 30, got '" + s + "'");
        }

        private static void positive(String option, double v, boolean zeroOk) throws InputException {
            if (!Double.isFinite(v) || v < 0 || (!zeroOk && v == 0)) {
                throw new InputException(option + ": must be a finite number " + (zeroOk ? ">= 0" : "> 0")
                        + ", got " + v);
            }
        }
    }
}
