package org.collisionsim.report;

/**
 * One position report of a drone, as written to drone-&lt;id&gt;.csv.
 *
 * @param timeS         simulated seconds since the start of the run
 */
public record TrackSample(double timeS, double latDeg, double lonDeg, double relativeAltM, double utmEastingM,
                          double utmNorthingM, double groundSpeedMps, double headingDeg, String mode) {
}
