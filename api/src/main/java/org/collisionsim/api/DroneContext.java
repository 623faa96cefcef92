package org.collisionsim.api;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletionStage;
import java.util.random.RandomGenerator;

/**
 * What the engine gives the protocol on one drone: its drone's state, the simulation clock, a radio, timers and
 * orders to its own drone. Every method may be called from the protocol's callbacks; none blocks.
 */
public interface DroneContext {

    int droneId();

    /** How many drones fly in the run: their ids are 1 to this. @since 1.1.0 */
    int droneCount();

    /** The horizontal speed this drone's mission is planned at (the scenario's speeds file), in m/s. @since 1.1.0 */
    double plannedSpeedMps();

    /**
     * This drone's random numbers, seeded from the run's seed ({@code --seed}) and the drone's id: a protocol that
     * draws only from it (in its callbacks) repeats to the byte, and another seed gives another draw. @since 1.1.0
     */
    RandomGenerator random();

    /**
     * A file of the protocol's own among the run's results, {@code protocol-files/drone-<id>/<fileName>} in the
     * results folder (the folder is made; the file is the protocol's to write, best in {@code testFinished}).
     *
     * @param fileName a plain name: letters, digits, '.', '-' and '_', not starting with '.'
     * @throws IllegalArgumentException for any other name
     * @since 1.1.0
     */
    Path resultFile(String fileName);

    /** The simulation clock, nanoseconds since the start of the run. */
    long nowNanos();

    /** When the test started (simulation nanos, the same for every drone), or -1 before. */
    long testStartNanos();

    /** The drone's latest telemetry. */
    OwnState state();

    /** The mission as uploaded: its positional items (seq 0 is home), in order. */
    List<Waypoint> mission();

    /** Items of the uploaded mission, positional or not (the last is the final LAND). */
    int missionItems();

    /** Broadcast datagrams to the other drones through the run's link model. */
    Radio radio();

    /** Runs {@code task} every {@code period} of simulated time, the first time at once, until cancelled. */
    Timer every(Duration period, Runnable task);

    /** Runs {@code task} once, after {@code delay} of simulated time. */
    Timer after(Duration delay, Runnable task);

    /*
     * Orders. Each is sent after the previous one has ended, in the order given; its outcome says whether the flight
     * controller took it (DONE), not that the drone has done it: the drone is on its way. The orders that go
     * somewhere also return when the drone got there (a Manoeuvre).
     */

    /** Hold position now (the drone is taken out of its mission and loiters). */
    CompletionStage<OrderOutcome> stop();

    /**
     * Fly to a point (altitude relative to home), out of the mission (guided). DONE means the flight controller took
     * the target, not that the drone is there: {@link #flyTo} tells the arrival too.
     */
    CompletionStage<OrderOutcome> moveTo(GeoPoint target);

    /**
     * {@link #moveTo}, and the arrival: the drone within 1 m of the target (3-D) and settled there (horizontal and
     * vertical speed under 0.3 m/s); not there within 30 s plus a second per metre of the distance at the order,
     * TIMED_OUT. Another order before then ends it REFUSED.
     *
     * @since 1.1.0
     */
    Manoeuvre flyTo(GeoPoint target);

    /**
     * Fly the rest of the mission at {@code altitudeM} (relative to home), staying in it: every item from the
     * current waypoint on is uploaded again at that altitude, and a drone flying its mission climbs (or descends)
     * to it at once, at ArduCopter's vertical speed limit, while going on towards the same waypoint; the mission
     * then goes on at the new altitude, from that waypoint. A drone out of its mission (stopped, moving aside) only
     * has its mission changed: it flies at the new altitude once it resumes. Arrived: the drone within 1 m of the
     * altitude and on its mission again; not within 30 s plus 2 s per metre of the climb, TIMED_OUT.
     *
     * <p>ArduCopter 3.5 has no "change altitude" in a mission (it refuses DO_CHANGE_ALTITUDE, and a re-uploaded
     * leg is only flown from its start), so the engine climbs in guided mode, velocity-controlled along the leg,
     * and hands the drone back to the mission at the same waypoint (docs/orders-notes.md).
     *
     * @since 1.1.0
     */
    Manoeuvre changeAltitude(double altitudeM);

    /**
     * Make mission item {@code seq} (a positional item of {@link #mission()}, not home) the current one: a drone
     * flying its mission turns to it at once; a drone out of its mission goes to it when it resumes. DONE once the
     * flight controller reports it current; REFUSED for a seq that is not a waypoint of the mission.
     *
     * @since 1.1.0
     */
    CompletionStage<OrderOutcome> setCurrentWaypoint(int seq);

    /**
     * Fly at this velocity (metres per second north, east and up), out of the mission (guided), until the next
     * order; {@code (0, 0, upMps)} holds the horizontal position and climbs or descends. ArduCopter drops a velocity
     * target after about 3 s, so the engine repeats it every second while it holds. The vertical part is limited by
     * the flight controller (ArduCopter 3.5: 2.5 m/s up by default).
     *
     * @since 1.1.0
     */
    CompletionStage<OrderOutcome> setVelocity(double northMps, double eastMps, double upMps);

    /** Go on with the mission from where it was left. */
    CompletionStage<OrderOutcome> resumeMission();

    /** Change the horizontal speed of the mission. */
    CompletionStage<OrderOutcome> setSpeed(double speedMps);

    /** Land where the drone is. */
    CompletionStage<OrderOutcome> land();

    /** The run's UTM projection (metres east, north; altitude kept as it is). */
    UtmPoint toUtm(GeoPoint p);

    GeoPoint toGeo(UtmPoint p);

    /** One line in the run's event log, prefixed with the drone. */
    void log(String message);
}
