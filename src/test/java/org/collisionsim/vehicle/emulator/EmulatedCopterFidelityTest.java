package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.assertj.core.data.Percentage.withPercentage;

import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MissionItemReached;
import java.util.List;
import org.collisionsim.geo.GeoPoint;
import org.collisionsim.mavlink.CopterMode;
import org.junit.jupiter.api.Test;

/** The emulator against the figures measured on the real ArduCopter V3.5.7 SITL (SPEC §5 and §9). */
class EmulatedCopterFidelityTest {

    private static final GeoPoint TARGET = new GeoPoint(39.47987251755895, -0.3323858446839183, 0);

    /** Timings of one AUTO flight: home → start waypoint → end waypoint → LAND. */
    record Flight(double autoToLastWaypointS, double lastWaypointToDisarmS, double topSpeedMps) {
        double autoToDisarmS() {
            return autoToLastWaypointS + lastWaypointToDisarmS;
        }
    }

    static Flight fly(GeoPoint start, GeoPoint end, double altM, float speedMps) {
        CopterHarness h = new CopterHarness(start, EmulatorOptions.arduCopter357());
        h.readyAndTakeOff(altM);
        h.setParam("WPNAV_SPEED", speedMps * 100);
        h.upload(List.of(CopterHarness.waypoint(0, start),
                CopterHarness.waypoint(1, start.withAltM(altM)),
                CopterHarness.waypoint(2, end.withAltM(altM)),
                CopterHarness.item(3, MavCmd.MAV_CMD_NAV_LAND, 0, 0, 0, 0, 0)));
        h.setCurrent(1);
        h.setMode(CopterMode.AUTO);
        double[] top = {0};
        double toLast = h.advanceUntil(() -> {
            top[0] = Math.max(top[0], h.state().groundSpeedMps());
            return h.receivedOf(MissionItemReached.class).stream().anyMatch(r -> r.seq() == 2);
        }, 600);
        double toDisarm = h.advanceUntil(() -> !h.state().armed(), 300);
        assertThat(h.state().relativeAltM()).isCloseTo(0, within(0.01));
        return new Flight(toLast, toDisarm, top[0]);
    }

    @Test
    void referenceFlightMatchesSitl() {
        Flight f = fly(CopterHarness.HOME, TARGET, 20, 10);
        System.out.printf("reference flight: AUTO->last WP %.1f s, ->disarmed %.1f s, top speed %.2f m/s%n",
                f.autoToLastWaypointS(), f.lastWaypointToDisarmS(), f.topSpeedMps());
        assertThat(f.autoToLastWaypointS()).isCloseTo(153, withPercentage(10));
        assertThat(f.lastWaypointToDisarmS()).isCloseTo(39, withPercentage(15));
        assertThat(f.topSpeedMps()).isCloseTo(10.08, withPercentage(5));
    }

    @Test
    void battery1WithoutAvoidanceMatchesSitl() {
        Flight d1 = fly(CopterHarness.HOME, TARGET, 5, 10);
        Flight d2 = fly(new GeoPoint(39.48678405952241, -0.3412982989545824, 10),
                new GeoPoint(39.47327648876747, -0.3415143406128095, 10), 5, 10);
        System.out.printf("battery test 1 at 5 m: drone 1 %.1f s, drone 2 %.1f s from AUTO to disarmed%n",
                d1.autoToDisarmS(), d2.autoToDisarmS());
        assertThat(d1.autoToDisarmS()).isCloseTo(174, withPercentage(10));
        assertThat(d2.autoToDisarmS()).isCloseTo(174, withPercentage(10));
    }
}
