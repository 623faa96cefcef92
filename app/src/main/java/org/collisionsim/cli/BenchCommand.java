package org.collisionsim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.stream.Stream;
import org.collisionsim.battery.BatteryPlan;
import org.collisionsim.battery.BatteryResults;
import org.collisionsim.clock.ClockMode;
import org.collisionsim.experiment.ExperimentListener;
import org.collisionsim.experiment.FlightBenchmark;
import org.collisionsim.experiment.Outcome;
import org.collisionsim.experiment.Phase;
import org.collisionsim.experiment.ProcessSample;
import org.collisionsim.experiment.Runner;
import org.collisionsim.link.LinkBench;
import org.collisionsim.link.LinkModel;
import org.collisionsim.link.LinkModels;
import org.collisionsim.api.InputException;
import org.collisionsim.report.LinkPlot;
import org.collisionsim.report.RunPlots;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.emulator.EmulatedBackend;
import org.collisionsim.vehicle.sitl.SitlBackend;
import org.collisionsim.vehicle.sitl.SitlBinary;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code collisionsim bench flight|battery|link|fidelity}: load tests and the fidelity tool. */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = "Load tests: 'flight' flies N emulated drones through a run without avoidance, 'battery' "
                + "times a battery (docs/performance.md); 'link' measures a link model's delivery against distance and "
                + "under contention (docs/link.md); 'fidelity' compares the emulator with SITL phase by phase "
                + "(docs/emulator-fidelity.md).",
        subcommands = {BenchCommand.Flight.class, BenchCommand.Battery.class, BenchCommand.Link.class,
                FidelityCommand.class})
final class BenchCommand implements Runnable {

    @Spec
    CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }

    private static Duration seconds(String option, double value) throws InputException {
        return Duration.ofNanos((long) (OptionRanges.positive(option, value, OptionRanges.MAX_DURATION_S) * 1e9));
    }

    private static void line(PrintWriter out, String label, String format, Object... values) {
        out.printf(Locale.ROOT, "%-26s %s%n", label + ":", String.format(Locale.ROOT, format, values));
    }

    @Command(name = "flight", mixinStandardHelpOptions = true,
            description = "Fly N emulated drones (one controller) through boot, setup, take-off and a "
                    + "measured window of the test, then land them. Exit code 4 if the run aborted.")
    static final class Flight implements Callable<Integer> {

        @Spec
        CommandSpec spec;

        @Option(names = "--drones", paramLabel = "N", required = true, description = "How many drones.")
        int drones;

        @Option(names = "--speedup", paramLabel = "S",
                description = "Simulated seconds per wall second on the scaled clock (default 1; implies --clock "
                        + "scaled).")
        Double speedup;

        @Option(names = "--clock", paramLabel = "virtual|scaled",
                description = "Virtual time (default without --speedup: as fast as the CPU allows, in-memory links) "
                        + "or the scaled clock (real UDP).")
        String clock;

        @Option(names = "--backend", paramLabel = "emulated|sitl", defaultValue = "emulated",
                description = "The built-in emulator (default) or one ArduCopter SITL process per drone (scaled "
                        + "clock, default speed-up 1; its logs under --out).")
        String backend;

        @Option(names = "--sitl-bin", paramLabel = "PATH",
                description = "The arducopter SITL binary (default: $ARDUCOPTER_BIN).")
        String sitlBin;

        @Option(names = "--out", paramLabel = "DIR",
                description = "Where SITL's logs go (default results/bench-flight-<time>/).")
        Path out;

        @Option(names = "--duration", paramLabel = "S", defaultValue = "60",
                description = "Measured window, simulated seconds of the test (default ${DEFAULT-VALUE}).")
        double durationS;

        @Override
        public Integer call() throws Exception {
            PrintWriter out = spec.commandLine().getOut();
            boolean sitl = SitlBackend.NAME.equals(backend);
            if (!sitl && !EmulatedBackend.NAME.equals(backend)) {
                throw new InputException("--backend: expected emulated or sitl, got '" + backend + "'");
            }
            ClockMode mode = FlightOptions.clock(clock, speedup != null, sitl ? backend : null);
            double s = OptionRanges.positive("--speedup", speedup == null ? 1 : speedup, OptionRanges.MAX_SPEEDUP);
            int n = OptionRanges.count("--drones", drones, 1, sitl ? SitlBackend.MAX_DRONES : Short.MAX_VALUE);
            FlightBenchmark.VehicleSource vehicles = null;
            if (sitl) {
                Path binary = SitlBinary.resolve(sitlBin, System.getenv());
                Path logs = FlightOptions.outDir(this.out, "bench-flight-sitl");
                vehicles = pace -> new SitlBackend(binary, FlightOptions.configDir().resolve(Runner.SITL_DEFAULTS),
                        logs, pace);
            }
            FlightBenchmark bench = new FlightBenchmark(n, s, mode, seconds("--duration", durationS), phases(out),
                    vehicles);
            out.printf(Locale.ROOT, "bench flight: %d %s drones, %s, window %s s%n", n, sitl ? "SITL" : "emulated",
                    FlightOptions.pace(mode, s), durationS);
            out.flush();
            FlightBenchmark.Result r = bench.run();
            out.println();
            line(out, "drones", "%d", r.drones());
            line(out, "clock", "%s", r.clock().label());
            line(out, "speed-up", "%.2f%s", r.speedup(), r.clock() == ClockMode.VIRTUAL ? " (achieved)" : "");
            line(out, "outcome", "%s%s", r.outcome(), r.abortReason() == null ? "" : " (" + r.abortReason() + ")");
            line(out, "window", "%.1f s simulated, %.1f s wall", r.windowSimS(), r.windowWallS());
            line(out, "real-time ratio", "%.3f (position reports received / expected)", r.realTimeRatio());
            if (sitl) {
                line(out, "vehicle time ratio", "%.3f (SITL's own clock over the run's, mean over the drones)",
                        r.emulatorRatio());
            }
            if (r.clock() == ClockMode.SCALED) {
                line(out, "late events", "%.3f s at most (wall time after their deadline)", r.lagWallS());
            }
            line(out, "CPU per drone", "%.3f %% of a core (process %.0f %%)", r.cpuPercentPerDrone(),
                    r.processCpuPercent());
            if (sitl) {
                line(out, "SITL CPU per drone", "%.3f %% of a core (all SITL processes %.0f %%)",
                        r.vehiclesCpuPercentPerDrone(), r.vehiclesCpuPercent());
            }
            line(out, "resident MB per drone", "%.2f (total RSS %.0f MB, JVM baseline %.0f MB)", r.rssMbPerDrone(),
                    r.rssBytes() / 1e6, r.rssBaselineBytes() / 1e6);
            line(out, "telemetry received", "%.0f messages/s", r.telemetryPerSecond());
            line(out, "controller frames dropped", "%d", r.framesDropped());
            out.flush();
            return Outcome.COMPLETED.label().equals(r.outcome()) ? 0 : Outcome.ABORTED.exitCode();
        }

        /** Phases only: per-drone lines would be thousands. */
        private static ExperimentListener phases(PrintWriter out) {
            return new ExperimentListener() {
                @Override
                public void phase(Phase phase, double simS) {
                    out.printf(Locale.ROOT, "[%8.1f s] phase: %s%n", simS, phase.label());
                    out.flush();
                }

                @Override
                public void waypointReached(int droneId, int seq, double simS) {
                }

                @Override
                public void event(String text, double simS) {
                }
            };
        }
    }

    @Command(name = "link", mixinStandardHelpOptions = true,
            description = "A link model's figures (docs/link.md): delivery of 1500-byte frames at 50 per second "
                    + "between two drones 10 to 600 m apart, then hovering drones within 100 m beaconing 628 bytes "
                    + "at 5 Hz: delivery, losses by collision, deferrals, airtime load, latency, wall time.")
    static final class Link implements Callable<Integer> {

        private static final double[] DISTANCES_M = {10, 50, 100, 150, 200, 300, 400, 500, 600};

        @Spec
        CommandSpec spec;

        @Option(names = "--link", paramLabel = "SPEC", defaultValue = "80211a",
                description = "Link model, as for run (default ${DEFAULT-VALUE}); repeatable, each measured in "
                        + "turn.")
        List<String> links;

        @Option(names = "--plot", paramLabel = "FILE",
                description = "Also plot the delivery against distance of every --link, beside the thesis' curve, "
                        + "into this PNG.")
        Path plot;

        @Option(names = "--drones", paramLabel = "N,N...", split = ",", defaultValue = "2,10,50,100",
                description = "Fleet sizes of the contention figure (default ${DEFAULT-VALUE}).")
        int[] drones;

        @Option(names = "--seconds", paramLabel = "S", defaultValue = "10",
                description = "Simulated seconds of each contention run (default ${DEFAULT-VALUE}).")
        double seconds;

        @Option(names = "--seed", paramLabel = "N", defaultValue = "1", description = "Seed (default 1).")
        long seed;

        @Override
        public Integer call() throws Exception {
            PrintWriter out = spec.commandLine().getOut();
            List<LinkModel> models = new ArrayList<>();
            for (String l : new LinkedHashSet<>(links)) {
                models.add(LinkModels.parse(l));
            }
            double simS = OptionRanges.positive("--seconds", seconds, OptionRanges.MAX_DURATION_S);
            for (int n : drones) {
                OptionRanges.count("--drones", n, 2, Short.MAX_VALUE);
            }
            if (plot != null && !Files.isDirectory(plot.toAbsolutePath().getParent())) {
                throw new InputException("--plot: " + plot.toAbsolutePath().getParent() + " is not a folder");
            }
            Map<String, List<LinkBench.DistancePoint>> curves = new LinkedHashMap<>();
            for (LinkModel model : models) {
                curves.put(model.spec(), measure(model, simS, out));
            }
            if (plot != null) {
                RunPlots.writePng(LinkPlot.delivery(curves), plot);
                out.println("plot written to " + plot);
            }
            return 0;
        }

        /** One link model's two figures, printed; its delivery against distance, for the plot. */
        private List<LinkBench.DistancePoint> measure(LinkModel model, double simS, PrintWriter out)
                throws IOException {
            out.printf(Locale.ROOT, "bench link: %s, seed %d%n%10s %10s%n", model.spec(), seed, "distance", "delivered");
            List<LinkBench.DistancePoint> curve = LinkBench.distance(model, DISTANCES_M, 200, 1500, seed);
            for (LinkBench.DistancePoint p : curve) {
                out.printf(Locale.ROOT, "%8.0f m %9.1f %%%n", p.distanceM(), 100 * p.ratio());
            }
            out.printf(Locale.ROOT, "%7s %9s %10s %10s %9s %8s %11s %7s%n", "drones", "sent", "delivered",
                    "collided", "deferred", "airtime", "latency", "wall");
            for (int n : drones) {
                long t0 = System.nanoTime();
                LinkBench.ContentionPoint c = LinkBench.contention(model, n, 100, simS, seed);
                out.printf(Locale.ROOT, "%7d %9d %9.1f%% %10d %9d %7.1f%% %8.3f ms %6.2fs%n", c.drones(), c.sent(),
                        100 * c.ratio(), c.lostByCollision(), c.deferred(), 100 * c.airtimeLoad(),
                        c.meanLatencyMs(), (System.nanoTime() - t0) / 1e9);
                out.flush();
            }
            return curve;
        }
    }


    @Command(name = "battery", mixinStandardHelpOptions = true,
            description = "Run a battery here (as 'battery' does) and report its wall time, CPU time and simulated "
                    + "seconds flown per wall second.")
    static final class Battery implements Callable<Integer> {

        @Spec
        CommandSpec spec;

        @Parameters(paramLabel = "DIR", defaultValue = "missions/thesis",
                description = "A folder of scenario folders (default ${DEFAULT-VALUE}).")
        Path dir;

        @Mixin
        BatteryPlanOptions battery;

        @Option(names = "--out", paramLabel = "DIR",
                description = "Results folder (default results/bench-battery-<time>/).")
        Path out;

        @Option(names = "--versus-scaled", paramLabel = "S",
                description = "Then run the same battery on the scaled clock at speed-up S, and show both.")
        Double versusScaled;

        @Override
        public Integer call() throws Exception {
            BatteryExecution execution = battery.execution();
            if (!battery.executor.executor.equals("local")) {
                throw new InputException("--executor: bench battery times the local executor only");
            }
            if (versusScaled != null) {
                OptionRanges.positive("--versus-scaled", versusScaled, OptionRanges.MAX_SPEEDUP);
            }
            Path outDir = FlightOptions.outDir(out, "bench-battery");
            PrintWriter o = spec.commandLine().getOut();
            BatteryPlan plan = battery.plan(dir, outDir);
            int exit = measure(o, execution, plan, outDir);
            if (versusScaled != null) {
                Path scaledDir = outDir.resolve("scaled");
                BatteryPlan scaled = battery.plan(dir, scaledDir, ClockMode.SCALED, versusScaled);
                exit = Math.max(exit, measure(o, execution, scaled, scaledDir));
            }
            return exit;
        }

        private int measure(PrintWriter o, BatteryExecution execution, BatteryPlan plan, Path outDir)
                throws Exception {
            ProcessSample before = ProcessSample.now();
            int exit = execution.execute(plan, outDir, plan.runs());
            ProcessSample after = ProcessSample.now();
            double wallS = (after.wallNanos() - before.wallNanos()) / 1e9;
            double cpuS = (after.cpuNanos() - before.cpuNanos()) / 1e9;
            double simS = BatteryResults.collect(plan, outDir).scenarios().stream()
                    .flatMap(s -> s.pairs().stream())
                    .flatMap(p -> Stream.of(p.withAvoidance(), p.withoutAvoidance()))
                    .filter(r -> r != null).mapToDouble(RunResult::testDurationS).sum();
            o.println();
            line(o, "runs", "%d (%d scenarios x 2 x %d seeds), %d workers, %s", plan.runs().size(),
                    plan.runs().size() / 2 / battery.runs, battery.runs, Math.min(execution.jobs(plan.backend()),
                    plan.runs().size()), FlightOptions.pace(ClockMode.ofLabel(plan.clock()),
                    plan.speedup()));
            line(o, "wall", "%.1f s (%.1f s per run)", wallS, wallS / plan.runs().size());
            line(o, "CPU", "%.1f s (%.0f %% of a core on average)", cpuS, 100 * cpuS / wallS);
            line(o, "simulated test time", "%.0f s, %.1f simulated s per wall s", simS, simS / wallS);
            o.flush();
            return exit;
        }
    }
}
