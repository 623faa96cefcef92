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

    /** Hold position now (the drone is taken out of its mission and loiters). */
    CompletionStage<OrderOutcome> stop();

    /** Fly to a point (altitude relative to home), out of the mission (guided). */
    CompletionStage<OrderOutcome> moveTo(GeoPoint target);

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
