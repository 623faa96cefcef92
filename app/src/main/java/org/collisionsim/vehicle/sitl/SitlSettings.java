package org.collisionsim.vehicle.sitl;

import java.nio.file.Path;
import java.time.Duration;
import org.collisionsim.vehicle.Wind;

/**
 * What every SITL process of a run shares.
 *
 * @param binary       the arducopter executable
 * @param defaults     the parameter defaults (SYSID_THISMAV is added per drone)
 * @param workRoot     the run's output folder: per-drone working folders and logs go there
 * @param speedup      simulated seconds per wall-clock second ({@code --speedup})
 * @param startTimeout how long a process may take to listen on its MAVLink port
 * @param stopGrace    how long a process may take to end after SIGTERM, before SIGKILL
 * @param mavproxy     the mavproxy.py executable put between each SITL and the controller, or null for none
 */
record SitlSettings(Path binary, SitlDefaults defaults, Path workRoot, double speedup, Duration startTimeout,
        Duration stopGrace, Path mavproxy) {

    SitlSettings withWind(Wind wind) {
        return new SitlSettings(binary, defaults.withWind(wind), workRoot, speedup, startTimeout, stopGrace, mavproxy);
    }

    SitlSettings withMavproxy(Path executable) {
        return new SitlSettings(binary, defaults, workRoot, speedup, startTimeout, stopGrace, executable);
    }
}
