package org.collisionsim.experiment;

import java.nio.file.Path;
import org.collisionsim.report.RunResult;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * The 3-D and precise orders flown on the emulator, on virtual time, by {@link OrdersProbe}; the same probe and the
 * same bounds on real SITL in {@link SitlOrdersFlightTest}. The bounds are the (altitude held within 1 m, the
 * mission resumed at the same item, the velocity followed) and the SITL 3.5.7 figures of docs/orders-notes.md.
 */
@ResourceLock(Flights.ONE_FLIGHT_AT_A_TIME)
class OrdersFlightTest {

    @TempDir
    Path temp;

    @Test
    void theProbeOrdersTakeEffectAndArrive() throws Exception {
        Flights.Log log = new Flights.Log();
        RunSpec base = Flights.spec(Flights.scenario("1-perpendicular"), temp, temp.resolve("out"), "none",
                Experiment.CollisionPolicy.RECORD);
        RunSpec spec = new RunSpec(base.scenario(), base.backend(), base.experiment(), null, base.configDir(),
                base.outDir(), OrdersProbe.configured(), base.medium(), base.link(), base.collisions(),
                base.vehicles());
        RunResult r = new Runner().run(spec, log);
        OrdersProbe.assertMeasured(r, log);
    }
}
