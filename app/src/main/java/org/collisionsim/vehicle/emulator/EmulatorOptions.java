package org.collisionsim.vehicle.emulator;

import java.time.Duration;
import org.collisionsim.vehicle.Wind;

/**
 * How an emulated copter differs between firmware generations and set-ups. Defaults behave like ArduCopter
 * V3.5.7 SITL.
 *
 * @param gpsWarmup          simulated time from boot until the EKF reports a usable absolute position
 * @param supportsDoSetMode  whether COMMAND_LONG DO_SET_MODE is accepted (Copter 3.6+) or answered UNSUPPORTED (3.5)
 * @param requestsMissionInt whether mission upload asks with MISSION_REQUEST_INT (4.x) or MISSION_REQUEST (3.5)
 * @param vzPositiveUp       whether GLOBAL_POSITION_INT.vz is positive while climbing, as 3.5.7 sends it (SITL:
 *                           +2.4 m/s climbing at 2.5 m/s), against the MAVLink spec's positive down, which 4.x follows
 * @param systemId           MAVLink system id (SITL: 1 for every instance)
 * @param wind               the wind the copters fly in ({@link WindGusts})
 * @param windSeed           seed of the gusts and of the GPS errors; each copter of a host draws its own streams
 *                           from it, in creation order
 * @param gpsNoiseM          standard deviation of the reported position's error on each horizontal axis
 *                           ({@link GpsNoise}); 0: exact
 */
public record EmulatorOptions(Duration gpsWarmup, boolean supportsDoSetMode, boolean requestsMissionInt,
                              boolean vzPositiveUp, int systemId, Wind wind, long windSeed, double gpsNoiseM) {

    public EmulatorOptions {
        if (gpsWarmup.isNegative()) {
            throw new IllegalArgumentException("negative GPS warm-up: " + gpsWarmup);
        }
        if (!(gpsNoiseM >= 0)) {
            throw new IllegalArgumentException("negative GPS noise: " + gpsNoiseM);
        }
        if (systemId < 1 || systemId > 255) {
            throw new IllegalArgumentException("system id outside 1..255: " + systemId);
        }
    }

    public static EmulatorOptions arduCopter357() {
        return new EmulatorOptions(Duration.ofSeconds(35), false, false, true, 1, Wind.CALM, 0, 0);
    }

    /**
     * Newer firmware: DO_SET_MODE supported, missions requested with MISSION_REQUEST_INT, GLOBAL_POSITION_INT.vz
     * positive down as the MAVLink spec says.
     */
    public static EmulatorOptions arduCopter4() {
        return new EmulatorOptions(Duration.ofSeconds(35), true, true, false, 1, Wind.CALM, 0, 0);
    }

    /** As SITL with SYSID_THISMAV set: drones sharing one link are told apart by it. */
    public EmulatorOptions withSystemId(int id) {
        return new EmulatorOptions(gpsWarmup, supportsDoSetMode, requestsMissionInt, vzPositiveUp, id, wind, windSeed,
                gpsNoiseM);
    }

    public EmulatorOptions withGpsWarmup(Duration d) {
        return new EmulatorOptions(d, supportsDoSetMode, requestsMissionInt, vzPositiveUp, systemId, wind, windSeed,
                gpsNoiseM);
    }

    public EmulatorOptions withGpsNoise(double sigmaM) {
        return new EmulatorOptions(gpsWarmup, supportsDoSetMode, requestsMissionInt, vzPositiveUp, systemId, wind,
                windSeed, sigmaM);
    }

    public EmulatorOptions withWind(Wind w, long seed) {
        return new EmulatorOptions(gpsWarmup, supportsDoSetMode, requestsMissionInt, vzPositiveUp, systemId, w, seed,
                gpsNoiseM);
    }
}
