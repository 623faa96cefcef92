package org.collisionsim.api;


/**
 * A positional item of the drone's uploaded mission.
 *
 * @param seq      its mission sequence number, as in {@link OwnState#currentWaypoint()}
 * @param position altitude relative to home
 * @param utm      the same in the run's UTM projection
 */
public record Waypoint(int seq, GeoPoint position, UtmPoint utm) {
}
