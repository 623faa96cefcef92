package org.collisionsim.avoidance;

import java.util.LinkedHashMap;
import java.util.Map;

import java.nio.file.Path;
import java.time.Duration;
import org.collisionsim.api.InputException;
import org.collisionsim.api.ParameterValues;
import org.collisionsim.api.Parameters;

/**
 * The engine's part of a run's configuration (SPEC §8): how actual collisions are judged. Its keys ({@link Parameters#MEDIUM}) may stand in any protocol's properties file.
 *
 * @param collisionDistanceM the radius of each drone's collision cylinder ({@code collision.distanceM})
 * @param collisionAltitudeM its half-height ({@code collision.altitudeM})
 */
public record MediumConfig(Duration collisionCheckPeriod, double collisionDistanceM,
                           double collisionAltitudeM) {

    public static MediumConfig defaults() {
        return of(Parameters.MEDIUM_DEFAULTS);
    }

    /** The medium's keys of {@code file} (null: the defaults); the other keys are the protocol's. */
    public static MediumConfig load(Path file) throws InputException {
        return of(Parameters.loadPart(file, Parameters.MEDIUM));
    }

    /** Its values under their file keys, as a properties file holds them. */
    public Map<String, String> toProperties() {
        Map<String, String> m = new LinkedHashMap<>();
        m.put("collision.checkPeriodMs", Long.toString(collisionCheckPeriod.toMillis()));
        m.put("collision.distanceM", Double.toString(collisionDistanceM));
        m.put("collision.altitudeM", Double.toString(collisionAltitudeM));
        return m;
    }

    private static MediumConfig of(ParameterValues v) {
        return new MediumConfig(v.millis("collision.checkPeriodMs"), v.decimal("collision.distanceM"),
                v.decimal("collision.altitudeM"));
    }
}
