package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import org.collisionsim.avoidance.BeaconExchange;
import org.collisionsim.clock.EventLoop;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.geo.Utm;
import org.collisionsim.link.Unrestricted;
import org.collisionsim.mission.MissionItem;
import org.collisionsim.api.DroneStats;
import org.junit.jupiter.api.Test;

class PluginAvoidanceTest {

    /** A run aborted while booting builds its results before the protocol started on any drone. */
    @Test
    void aDroneTheProtocolNeverStartedOnHasAvoidedNothing() throws Exception {
        GeoPoint home = new GeoPoint(39.48, -0.35, 0);
        try (EventLoop loop = EventLoop.virtual(); CallbackWatchdog watchdog = new CallbackWatchdog()) {
            PluginAvoidance avoidance = new PluginAvoidance(ProtocolCatalog.builtIn().find("thesis").configure(null),
                    new MemoryMedium(new BeaconExchange(new Unrestricted(), new SplittableRandom(1)), loop, 1), loop,
                    Utm.containing(home), Map.of(1, List.of(MissionItem.waypoint(home))),
                    new PluginRun(1, Map.of(1, 10.0), 1, null), ExperimentListener.SILENT, watchdog);

            assertThat(avoidance.stats(1, loop.nanos())).isEqualTo(DroneStats.NONE);
            assertThat(avoidance.isHolding(1)).isFalse();
            assertThat(avoidance.emergencyLanded(1)).isFalse();
            assertThat(avoidance.failure(1)).isEmpty();
            assertThat(avoidance.fatal()).isNull();
            avoidance.close();
        }
    }
}
