package org.collisionsim.protocol.thesis;

import java.time.Duration;

/**
 * Every parameter of the avoidance protocol (SPEC §8 defaults in {@link #defaults()}, the file
 * {@code config/protocol.properties} holds the same values with their keys).
 */
public record ProtocolConfig(
        Duration beaconPeriod,
        Duration beaconJitter,
        int beaconsPerRenewal,
        Duration beaconExpiration,
        Duration beaconHorizon,
        Duration hop,
        double minSpeedToPredictMps,
        int maxPoints,
        Duration collisionCheckPeriod,
        double collisionDistanceM,
        double collisionAltitudeM,
        double riskDistanceM,
        double riskAltitudeM,
        Duration riskTime,
        double maxDistanceToRiskM,
        Duration riskCheckPeriod,
        double safeDistanceM,
        Duration standStillWait,
        Duration overtakeCheck,
        Duration relistenAfterSolving,
        Duration deadlockTimeout) {

    public static ProtocolConfig defaults() {
        return new ProtocolConfig(
                Duration.ofMillis(200), Duration.ZERO, 5, Duration.ofSeconds(10), Duration.ofSeconds(25),
                Duration.ofMillis(500),
                1.0, 50,
                Duration.ofMillis(500), 5.0, 20.0,
                20.0, 50.0, Duration.ofMillis(500), 90.0,
                Duration.ofSeconds(1), 7.5,
                Duration.ofSeconds(5), Duration.ofSeconds(5), Duration.ofSeconds(5),
                Duration.ofSeconds(120));
    }
}
