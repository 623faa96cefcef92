package org.collisionsim.experiment;

import java.util.ArrayList;
import java.util.List;
import org.collisionsim.clock.SimClock;
import org.collisionsim.geo.GeoPoint;
import org.collisionsim.geo.Geodesy;
import org.collisionsim.geo.Utm;
import org.collisionsim.geo.UtmPoint;
import org.collisionsim.mavlink.Drone;
import org.collisionsim.mavlink.DroneListener;
import org.collisionsim.mavlink.DroneState;
import org.collisionsim.mission.Mission;
import org.collisionsim.report.TrackSample;
import org.collisionsim.vehicle.Vehicle;

/**
 * One drone during a run: its vehicle, its controller handle, and what the experiment watches about it (waypoints
 * reached, progress, landing, track). Telemetry callbacks arrive on the MAVLink I/O thread; the experiment thread
 * reads the volatile fields.
 */
final class DroneRun implements DroneListener {

    /** Moving less than this is no progress. */
    private static final double PROGRESS_M = 1.0;

    final int id;
    final Mission mission;
    final double speedMps;
    final Vehicle vehicle;
    final Drone drone;
    /** seq of the last item uploaded before the appended LAND. */
    final int lastMissionSeq;

    private final SimClock clock;
    private final Utm utm;
    private final boolean recordTracks;
    private final ExperimentListener listener;
    private final Object notifier;
    /** Raw reports, turned into TrackSamples (UTM) by {@link #track()}: no projection on the MAVLink I/O thread. */
    private final List<Report> track = new ArrayList<>();

    private volatile boolean testRunning;
    private volatile int waypointsReached;
    private volatile long progressNanos;
    private volatile long landedNanos = -1;
    /** The vehicle's own boot time (ms) at the start of the test and at its landing, -1 until known. */
    private volatile long testStartVehicleMs = -1;
    private volatile long landedVehicleMs = -1;
    /** The drone flew its mission to the appended LAND (MISSION_CURRENT reached it). */
    private volatile boolean reachedLand;
    private GeoPoint progressPoint;

    DroneRun(int id, Mission mission, double speedMps, Vehicle vehicle, Drone drone, SimClock clock, Utm utm,
             boolean recordTracks, ExperimentListener listener, Object notifier) {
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
        this.notifier = notifier;
    }

    void testStarted(long nowNanos) {
        progressNanos = nowNanos;
        testStartVehicleMs = drone.vehicleBootMs();
        testRunning = true;
    }

    @Override
    public void onState(DroneState s) {
        long now = clock.nanos();
        if (s.hasPosition()) {
            if (recordTracks) {
                synchronized (track) {
                    track.add(new Report(now, drone.vehicleBootMs(), s));
                }
            }
            if (testRunning) {
                GeoPoint p = s.position().withAltM(s.relativeAltM());
                if (progressPoint == null || Geodesy.distance3dM(p, progressPoint) >= PROGRESS_M) {
                    progressPoint = p;
                    progressNanos = now;
                }
            }
        }
        if (testRunning && s.currentWaypoint() > lastMissionSeq) {
            reachedLand = true;
        }
        if (testRunning && !s.armed() && landedNanos < 0) {
            landedNanos = now;
            landedVehicleMs = drone.vehicleBootMs();
            listener.event("drone " + id + " landed and disarmed", now / 1e9);
        }
        synchronized (notifier) {
            notifier.notifyAll();
        }
    }

    @Override
    public void onWaypointReached(int seq) {
        if (!testRunning) {
            return;
        }
        waypointsReached = Math.max(waypointsReached, Math.min(seq, lastMissionSeq));
        progressNanos = clock.nanos();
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
    }

    long progressNanos() {
        return progressNanos;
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
        long end = landedVehicleMs >= 0 ? landedVehicleMs : drone.vehicleBootMs();
        return testStartVehicleMs < 0 || end < 0 ? Double.NaN : (end - testStartVehicleMs) / 1000.0;
    }

    List<TrackSample> track() {
        List<Report> reports;
        synchronized (track) {
            reports = List.copyOf(track);
        }
        List<TrackSample> out = new ArrayList<>(reports.size());
        for (Report r : reports) {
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
