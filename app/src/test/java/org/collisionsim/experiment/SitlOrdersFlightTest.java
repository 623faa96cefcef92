package org.collisionsim.experiment;

import java.nio.file.Path;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.link.LinkModels;
import org.collisionsim.mission.Scenario;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.sitl.RealSitl;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@link OrdersProbe} on two real ArduCopter SITL processes (ARDUCOPTER_BIN; skipped without it), same bounds. */
@Tag("sitl")
class SitlOrdersFlightTest {

    /** Low enough that a loaded 2-core machine keeps up (see SitlFlightTest). */
    private static final double SPEEDUP = 3;

    @TempDir
    Path out;

    @Test
    void theProbeOrdersTakeEffectAndArriveOnSitl() throws Exception {
        Path binary = RealSitl.binaryOrSkip();
        Scenario scenario = Flights.scenario("1-perpendicular");
        Flights.Log log = new Flights.Log();
        RunSpec spec = new RunSpec(scenario, "sitl", ExperimentConfig.defaults(2, SPEEDUP, 5, 1), binary,
                Path.of("config"), out, OrdersProbe.configured(), MediumConfig.defaults(),
                LinkModels.parse("unrestricted"), Experiment.CollisionPolicy.RECORD);
        RunResult r = new Runner().run(spec, log);
        OrdersProbe.assertMeasured(r, log);
    }
}
