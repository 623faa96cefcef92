package org.collisionsim.report;

/**
 * One position report of a drone, as written to drone-&lt;id&gt;.csv.
 *
 * @param timeS         simulated seconds since the start of the run
 * @param armed         whether the vehicle's HEARTBEAT said armed: where the flight ends (disarmed after landing)
 * @param vehicleTimeS  the vehicle's own clock in that report (time_boot_ms), or NaN when it sent none: SITL's
 *                      phases are timed on it, since a SITL that lags stretches the simulated seconds
 */
public record TrackSample(double timeS, double latDeg, double lonDeg, double relativeAltM, double utmEastingM,
                          double utmNorthingM, double groundSpeedMps, double headingDeg, String mode,
                          boolean armed, double vehicleTimeS) {
}
