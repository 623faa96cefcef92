package org.collisionsim.protocol.orca;

import java.time.Duration;

/** The ORCA plug-in's parameters, read once per run (see {@link OrcaFactory#PARAMETERS}). */
record OrcaSettings(Duration beaconPeriod, Duration period, double neighbourRangeM, double timeHorizonS,
                    double radiusM, double maxSpeedMps, double engageMps, double reorderMps, Duration orderInterval,
                    double releaseS) {
}
