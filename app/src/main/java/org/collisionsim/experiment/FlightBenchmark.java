package org.collisionsim.experiment;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.api.InputException;
import org.collisionsim.api.Protocol;
import org.collisionsim.clock.ClockMode;
import org.collisionsim.clock.EventLoop;
import org.collisionsim.link.Unrestricted;
import org.collisionsim.vehicle.VehicleBackend;
import org.collisionsim.vehicle.emulator.EmulatedBackend;
import org.collisionsim.vehicle.sitl.SitlBackend;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.geo.Utm;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.mavlink.Drone;
import org.collisionsim.mavlink.MavController;
import org.collisionsim.mavlink.MavControllerConfig;
import org.collisionsim.mavlink.MavStats;
import org.collisionsim.mission.Mission;
import org.collisionsim.mission.MissionItem;
import org.collisionsim.mission.Scenario;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.emulator.EmulatorOptions;

/**
 * Load test of the flight path ({@code bench flight --drones N}): N emulated copters (or SITL processes) and one
 * {@link MavController}, assembled as every run is ({@link RunAssembly}) on virtual time or paced, flown through the
 * whole {@link Experiment} lifecycle without avoidance. The drones stand
 * on a line {@value #SPACING_M} m apart and fly north and back at {@value #ALTITUDE_M} m, at 5 to 10 m/s, on legs
 * sized so that they are still flying when the measured window ends. The window is the first {@code window} of
 * simulated time of the test; figures are taken at its start and end (see docs/performance.md).
 */
public final class FlightBenchmark {

    public static final double SPACING_M = 30;
    public static final double ALTITUDE_M = 10;
    /** The thesis' reference home. */
    static final GeoPoint ORIGIN = new GeoPoint(39.48002291664762, -0.349832986208919, 0);
    /** Boot is not what is measured: a short EKF warm-up instead of SITL's 35 s. */
    private static final Duration GPS_WARMUP = Duration.ofSeconds(5);
    /** WPNAV_ACCEL's default, 100 cm/s². */
    private static final double ACCEL_MPS2 = 1.0;
    /** Flight left after the window, so that no drone lands inside it. */
    private static final double TAIL_S = 8;
    private static final double MIN_LEG_M = 20;

    /**
     * @param outcome             how the experiment ended (completed, aborted)
     * @param abortReason         why it aborted, else null
     * @param windowSimS          simulated seconds measured (less than asked if the test ended first)
     * @param speedup             scaled: the clock's; virtual: simulated over wall seconds of the window, the
     *                            speed the CPU allowed
     * @param windowWallS         wall seconds of that window
     * @param realTimeRatio       position reports the controller received per drone per simulated second, divided
     *                            by the stream rate asked for
     * @param emulatorRatio       simulated time the vehicles advanced over the run's simulated time: 1 by
     *                            construction for the emulator, which runs on the run's loop; on SITL the
     *                            vehicles' own clock rate
     * @param lagWallS            paced: the longest an event ran after its wall deadline (NaN on virtual time)
     * @param processCpuPercent   CPU of the whole process, percent of one core
     * @param rssBaselineBytes    resident memory before anything was started (the JVM alone); -1 unknown
     * @param rssBytes            resident memory at the end of the window; -1 unknown
     * @param telemetryPerSecond  MAVLink frames the controller decoded per wall second
     * @param framesDropped       frames the controller dropped in the window (bad, unroutable, unsendable)
     * @param vehiclesCpuPercent  SITL: CPU of the vehicles' processes in the window, percent of one core (NaN on the
     *                            emulator, which runs in this process)
     */
    public record Result(int drones, ClockMode clock, double speedup, String outcome, String abortReason, double windowSimS,
                         double windowWallS, double realTimeRatio, double emulatorRatio, double lagWallS,
                         double processCpuPercent, long rssBaselineBytes, long rssBytes, double telemetryPerSecond,
                         long framesDropped, double vehiclesCpuPercent) {

        public double cpuPercentPerDrone() {
            return processCpuPercent / drones;
        }

        public double vehiclesCpuPercentPerDrone() {
            return vehiclesCpuPercent / drones;
        }

        public double rssMbPerDrone() {
            return rssBytes < 0 ? Double.NaN : rssBytes / 1e6 / drones;
        }
    }

    private final int drones;
    private final double speedup;
    private final ClockMode clock;
    private final Duration window;
    private final ExperimentListener listener;
    private final VehicleSource vehicles;

    /** Makes the benchmark's SITL vehicles (the emulator's are made here). */
    public interface VehicleSource {
        VehicleBackend sitl(double speedup) throws InputException;
    }

    /** On the built-in emulator. */
    public FlightBenchmark(int drones, double speedup, ClockMode clock, Duration window,
                           ExperimentListener listener) {
        this(drones, speedup, clock, window, listener, null);
    }

    /**
     * @param speedup the scaled clock's; on virtual time the result's speed-up is what the CPU achieved
     * @param sitl    null: the emulator; else the SITL processes (scaled clock only)
     */
    public FlightBenchmark(int drones, double speedup, ClockMode clock, Duration window,
                           ExperimentListener listener, VehicleSource sitl) {
        if (sitl != null && clock == ClockMode.VIRTUAL) {
            throw new IllegalArgumentException("SITL keeps its own time: no virtual clock");
        }
        if (drones < 1) {
            throw new IllegalArgumentException("drones must be at least 1, got " + drones);
        }
        if (window.isNegative() || window.isZero()) {
            throw new IllegalArgumentException("the window must be positive, got " + window);
        }
        this.drones = drones;
        this.speedup = speedup;
        this.clock = clock;
        this.window = window;
        this.listener = listener;
        this.vehicles = sitl;
    }

    public Result run() throws IOException, InputException {
        long rssBaseline = ProcessSample.currentRssBytes();
        ExperimentConfig config = ExperimentConfig.defaults(drones, speedup, ALTITUDE_M, 1).withRecordTracks(false)
                .withClock(clock);
        RunSpec spec = new RunSpec(scenario(drones, window), vehicles == null ? EmulatedBackend.NAME : SitlBackend.NAME,
                config, null, null, null, none(), MediumConfig.defaults(), new Unrestricted(),
                Experiment.CollisionPolicy.RECORD);
        RunAssembly.check(spec);
        Meter meter = new Meter();
        Runner.Backends backends = (s, loop) -> vehicles != null ? vehicles.sitl(speedup)
                : Runner.emulator(s, loop, EmulatorOptions.arduCopter357().withGpsWarmup(GPS_WARMUP));
        try (RunAssembly run = new RunAssembly(spec, backends, meter, RunControl.automatic())) {
            meter.attach(run.loop(), run.controller());
            RunResult result = Runner.fly(run, "bench-flight");
            return meter.result(result, rssBaseline, MavControllerConfig.defaults().streamRateHz());
        }
    }

    private static Protocol none() {
        try {
            return ProtocolCatalog.builtIn().find("none").configure(null);
        } catch (InputException e) {
            throw new IllegalStateException(e);
        }
    }

    /** N drones on a line east of {@link #ORIGIN}, each flying north and back; speeds 5, 6 .. 10, 5, 6 .. m/s. */
    static Scenario scenario(int drones, Duration window) {
        Utm utm = Utm.containing(ORIGIN);
        UtmPoint origin = utm.toUtm(ORIGIN);
        List<Mission> missions = new ArrayList<>();
        List<Double> speeds = new ArrayList<>();
        for (int id = 1; id <= drones; id++) {
            double speed = 5 + (id - 1) % 6;
            // out and back, each leg from rest to rest: 2 (L / v + v / a) seconds
            double legM = Math.max(MIN_LEG_M, speed * ((window.toMillis() / 1e3 + TAIL_S) / 2 - speed / ACCEL_MPS2));
            double east = origin.eastingM() + SPACING_M * (id - 1);
            GeoPoint start = at(utm, origin, east, origin.northingM());
            GeoPoint far = at(utm, origin, east, origin.northingM() + legM);
            missions.add(new Mission("drone " + id, Path.of("generated"),
                    List.of(MissionItem.waypoint(start), MissionItem.waypoint(far), MissionItem.waypoint(start))));
            speeds.add(speed);
        }
        return new Scenario("bench-flight", Path.of("generated"), missions, speeds);
    }

    private static GeoPoint at(Utm utm, UtmPoint origin, double eastingM, double northingM) {
        GeoPoint p = utm.toGeo(new UtmPoint(eastingM, northingM, 0, origin.zone(), origin.south()));
        return new GeoPoint(p.latDeg(), p.lonDeg(), ALTITUDE_M);
    }

    /** The figures at one instant; {@code vehicleRate} the SITL vehicles' mean clock rate so far (NaN on the emulator). */
    private record Sample(ProcessSample process, long simNanos, long positions, MavStats mav, double vehicleRate,
                          long vehiclesCpuNanos, double lagWallS) {
    }

    /**
     * Watches the experiment's phases: samples the position reports received and the rest at the start of the test and
     * {@code window} later (or when the test ends, if sooner).
     */
    private final class Meter extends ForwardingListener {
        private EventLoop loop;
        private MavController controller;
        private Sample start;
        private Sample end;

        Meter() {
            super(listener);
        }

        /** What it measures: given once the run is assembled, before it flies. */
        void attach(EventLoop runLoop, MavController runController) {
            loop = runLoop;
            controller = runController;
        }

        @Override
        public void phase(Phase phase, double simS) {
            super.phase(phase, simS);
            switch (phase) {
                case TEST_IN_PROGRESS -> {
                    start = sample();
                    loop.after(window, this::finish);
                }
                case TEST_FINISHED, SHUTTING_DOWN -> finish();
                default -> {
                }
            }
        }

        private void finish() {
            if (start != null && end == null) {
                end = sample();
            }
        }

        private Sample sample() {
            long positions = controller.drones().stream().mapToLong(d -> d.telemetry().positionReports()).sum();
            return new Sample(ProcessSample.now(), loop.nanos(), positions, controller.stats(),
                    vehicles == null ? Double.NaN : meanVehicleClockRate(),
                    vehicles == null ? 0 : ProcessSample.descendantsCpuNanos(),
                    loop.isPaced() ? loop.pacing().maxLagWallS() : Double.NaN);
        }

        /** SITL: vehicle seconds per simulated second, averaged over the drones (what SITL delivered). */
        private double meanVehicleClockRate() {
            return controller.drones().stream().mapToDouble(d -> d.telemetry().vehicleClockRate()).filter(r -> !Double.isNaN(r))
                    .average().orElse(Double.NaN);
        }

        Result result(RunResult run, long rssBaseline, int streamRateHz) {
            Sample a = start;
            Sample b = end;
            if (a == null || b == null) {
                return new Result(drones, FlightBenchmark.this.clock, speedup, run.outcome(), run.abortReason(), 0, 0, Double.NaN, Double.NaN,
                        Double.NaN, Double.NaN, rssBaseline, ProcessSample.currentRssBytes(), Double.NaN, 0, Double.NaN);
            }
            double simS = (b.simNanos - a.simNanos) / 1e9;
            double wallS = (b.process.wallNanos() - a.process.wallNanos()) / 1e9;
            double ratio = (b.positions - a.positions) / (drones * simS * streamRateHz);
            double emulatorRatio = vehicles != null ? b.vehicleRate : 1;
            double lag = b.lagWallS; // at the window's end: the shutdown's closing of a hundred processes is not measured
            return new Result(drones, FlightBenchmark.this.clock,
                    FlightBenchmark.this.clock == ClockMode.VIRTUAL ? simS / wallS : speedup, run.outcome(), run.abortReason(), simS, wallS, ratio, emulatorRatio,
                    lag, b.process.cpuPercentSince(a.process), rssBaseline, b.process.rssBytes(),
                    (b.mav.received() - a.mav.received()) / wallS, b.mav.dropped() - a.mav.dropped(),
                    vehicles == null ? Double.NaN : 100.0 * (b.vehiclesCpuNanos - a.vehiclesCpuNanos) / 1e9 / wallS);
        }
    }
}
