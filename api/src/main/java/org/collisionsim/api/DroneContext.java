package org.collisionsim.api;

import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletionStage;

/**
 * What the engine gives the protocol on one drone: its drone's state, the simulation clock, a radio, timers and
 * orders to its own drone. Every method may be called from the protocol's callbacks; none blocks.
 */
public interface DroneContext {

    int droneId();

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
