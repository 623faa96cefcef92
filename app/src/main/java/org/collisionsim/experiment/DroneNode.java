package org.collisionsim.experiment;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.collisionsim.clock.SimClock;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.geo.Geodesy;
import org.collisionsim.geo.Utm;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.mavlink.Drone;
import org.collisionsim.mavlink.DroneListener;
import org.collisionsim.mavlink.DroneState;
import org.collisionsim.mission.Mission;
import org.collisionsim.report.TrackSample;
import org.collisionsim.vehicle.Vehicle;

/**
 * One drone of a run, and everything it is made of: its vehicle, its MAVLink {@link Drone} (connection, telemetry,
 * actions, mission transfer), its protocol context and radio once the protocol starts, and what the experiment
 * watches about it (waypoints reached, progress, landing, track). Everything runs on the run's event loop:
 * telemetry callbacks and the experiment's checks alike.
 */
final class DroneNode implements DroneListener {

    /** Moving less than this is no progress. */
    private static final double PROGRESS_M = 1.0;

    final int id;
    final Mission mission;
    final double speedMps;
    final Vehicle vehicle;
    final Drone drone;
    /** seq of the last item uploaded before the appended LAND. */
    final int lastMissionSeq;
    /** The protocol on this drone (its context, radio, timers, orders); null until the protocol starts. */
    PluginDrone protocol;

    private final SimClock clock;
    private final Utm utm;
    private final boolean recordTracks;
    private final ExperimentListener listener;
    /** Raw reports, turned into TrackSamples (UTM) by {@link #track()}: no projection per position report. */
    private final List<Report> track = new ArrayList<>();

    private boolean testRunning;
    private int waypointsReached;
    private long progressNanos;
    /** The vehicle's own time (ms since boot) at the last progress, -1 while unknown. */
    private long progressVehicleMs = -1;
    private long landedNanos = -1;
    /** The vehicle's own boot time (ms) at the start of the test and at its landing, -1 until known. */
    private long testStartVehicleMs = -1;
    private long landedVehicleMs = -1;
    /** The drone flew its mission to the appended LAND (MISSION_CURRENT reached it). */
    private boolean reachedLand;
    private GeoPoint progressPoint;

    DroneNode(int id, Mission mission, double speedMps, Vehicle vehicle, Drone drone, SimClock clock, Utm utm,
             boolean recordTracks, ExperimentListener listener) {
        this.id = id;
        this.mission = mission;
        this.speedMps = speedMps;
        this.vehicle = vehicle;
        this.drone = drone;
        this.lastMissionSeq = mission.items().size();
        this.clock = clock;
        this.utm = utm;
        this.recordTracks = recordTracks;
        this.listener = listener;
    }

    void testStarted(long nowNanos) {
        progressNanos = nowNanos;
        testStartVehicleMs = drone.telemetry().vehicleBootMs();
        testRunning = true;
    }

    @Override
    public void onState(DroneState s) {
        long now = clock.nanos();
        if (s.hasPosition()) {
            if (recordTracks) {
                track.add(new Report(now, drone.telemetry().vehicleBootMs(), s));
            }
            if (testRunning) {
                GeoPoint p = s.relativePosition();
                if (progressPoint == null || Geodesy.distance3dM(p, progressPoint) >= PROGRESS_M) {
                    progressPoint = p;
                    progressed(now);
                }
            }
        }
        if (testRunning && s.currentWaypoint() > lastMissionSeq) {
            reachedLand = true;
        }
        if (testRunning && !s.armed() && landedNanos < 0) {
            landedNanos = now;
            landedVehicleMs = drone.telemetry().vehicleBootMs();
            listener.event("drone " + id + " landed and disarmed", now / 1e9);
            if (protocol != null) {
                protocol.landed();
            }
        }
    }

    @Override
    public void onWaypointReached(int seq) {
        if (!testRunning) {
            return;
        }
        waypointsReached = Math.max(waypointsReached, Math.min(seq, lastMissionSeq));
        progressed(clock.nanos());
        listener.waypointReached(id, seq, clock.seconds());
    }

    @Override
    public void onStatusText(int severity, String text) {
        if (severity <= 4) {
            listener.event("drone " + id + ": " + text, clock.seconds());
        }
    }

    /** Whether the drone got to the end of its mission (it reached its last waypoint or the LAND after it). */
    boolean finishedMission() {
        return reachedLand || waypointsReached >= lastMissionSeq;
    }

    int waypointsReached() {
        return waypointsReached;
    }

    /** Counts as progress: the protocol holds the drone on purpose. */
    void progressed(long nowNanos) {
        progressNanos = nowNanos;
        progressVehicleMs = vehicleMs();
    }

    /** Whether it made no progress for {@code timeout}: on the run's clock and on its own (when it tells it). */
    boolean stalled(long nowNanos, Duration timeout) {
        return outlasted(progressNanos, progressVehicleMs, nowNanos, timeout);
    }

    /** The vehicle's own time in its latest report (ms since boot), or -1 before one. */
    long vehicleMs() {
        return drone.telemetry().vehicleBootMs();
    }

    /**
     * Whether {@code timeout} has passed since an instant (run's clock {@code sinceNanos}, vehicle's own clock
     * {@code sinceVehicleMs}, -1 if unknown then) on both clocks: a vehicle outside the JVM that its host starves
     * lives slower than the run's clock, and is judged on its own time. The emulator's own clock is the run's.
     */
    boolean outlasted(long sinceNanos, long sinceVehicleMs, long nowNanos, Duration timeout) {
        if (nowNanos - sinceNanos <= timeout.toNanos()) {
            return false;
        }
        long vehicleNow = vehicleMs();
        return sinceVehicleMs < 0 || vehicleNow < 0 || vehicleNow - sinceVehicleMs > timeout.toMillis();
    }


    boolean landed() {
        return landedNanos >= 0;
    }

    long landedNanos() {
        return landedNanos;
    }

    /**
     * Seconds of the vehicle's own clock from the start of the test to its landing (or to its latest report if
     * it has not landed), or NaN without its boot times.
     */
    double vehicleFlightS() {
        long end = landedVehicleMs >= 0 ? landedVehicleMs : drone.telemetry().vehicleBootMs();
        return testStartVehicleMs < 0 || end < 0 ? Double.NaN : (end - testStartVehicleMs) / 1000.0;
    }

    List<TrackSample> track() {
        List<TrackSample> out = new ArrayList<>(track.size());
        for (Report r : track) {
            DroneState s = r.state();
            UtmPoint u = utm.toUtm(s.position());
            out.add(new TrackSample(r.nanos() / 1e9, s.position().latDeg(), s.position().lonDeg(), s.relativeAltM(),
                    u.eastingM(), u.northingM(), s.groundSpeedMps(), s.headingDeg(), s.mode().name(),
                    s.armed(), r.vehicleMs() < 0 ? Double.NaN : r.vehicleMs() / 1000.0));
        }
        return out;
    }

    /** One position report as it arrived, with the vehicle's own time since boot then (-1: none yet). */
    private record Report(long nanos, long vehicleMs, DroneState state) {
    }
}
