package org.collisionsim.mission;

import org.collisionsim.api.InputException;
import com.code_intelligence.jazzer.junit.FuzzTest;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Timeout;

/**
 * Hostile mission and speeds files: whatever the bytes, a reader returns missions or throws the one-line
 * {@link InputException}, within a bounded time. Regression mode (the default) replays the committed corpus in
 * src/test/resources/org/collisionsim/mission/MissionReadersFuzzTestInputs/; {@code JAZZER_FUZZ=1} fuzzes one
 * method (docs/reliability.md). The timeout bounds each input, and becomes libFuzzer's per-input timeout.
 */
@Timeout(value = 10, unit = TimeUnit.SECONDS)
class MissionReadersFuzzTest {

    private final HostileInput kml = new HostileInput("mission.kml");
    private final HostileInput wpl = new HostileInput("drone.waypoints");
    private final HostileInput plan = new HostileInput("drone.plan");
    private final HostileInput speeds = new HostileInput("speeds.txt");

    @FuzzTest(maxDuration = "30s")
    void kml(byte[] content) {
        kml.check(content, f -> new KmlReader().read(f));
    }

    @FuzzTest(maxDuration = "30s")
    void qgcWpl(byte[] content) {
        wpl.check(content, f -> new QgcWplReader().read(f));
    }

    @FuzzTest(maxDuration = "30s")
    void qgcPlan(byte[] content) {
        plan.check(content, f -> new QgcPlanReader().read(f));
    }

    @FuzzTest(maxDuration = "30s")
    void speeds(byte[] content) {
        speeds.check(content, f -> new SpeedsReader().read(f));
    }
}
