package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.assertj.core.data.Percentage.withPercentage;

import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MissionItemReached;
import java.util.List;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mavlink.CopterMode;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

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
        // SPEC §5 says 39 s; the same flight through this product on the same SITL binary, timed on SITL's own clock
        // (docs/emulator-fidelity.md, "Reference flight"), took 32 s: the landing from a fast waypoint and 3.5's
        // disarm at the end of the mission leave no 10 s DISARM_DELAY in it
        assertThat(f.lastWaypointToDisarmS()).isCloseTo(32, withPercentage(15));
        assertThat(f.topSpeedMps()).isCloseTo(10.08, withPercentage(5));
    }

    /** SPEC §9 second table: take-off to 5 m, AUTO, LAND; SITL seconds from the start of AUTO to disarmed. */
    @ParameterizedTest(name = "battery test {0} drone {1}")
    @CsvSource({
        "1, 1, -0.349832986208919, 39.48002291664762, -0.3323858446839183, 39.47987251755895, 10, 174",
        "1, 2, -0.3412982989545824, 39.48678405952241, -0.3415143406128095, 39.47327648876747, 10, 174",
        "2, 1, -0.34888297714526, 39.4837081827146, -0.3324118588025864, 39.47928256003704, 10, 174",
        "2, 2, -0.3324118588025864, 39.47928256003704, -0.34888297714526, 39.4837081827146, 10, 174",
        "3, 1, -0.3433909417208917, 39.48170738501614, -0.333153304173787, 39.47877694179415, 5, 206",
        "3, 2, -0.3501843261128411, 39.48365486619155, -0.3338898583676667, 39.4789786696093, 10, 173",
        "4, 1, -0.347882127992527, 39.48295200366152, -0.3314736140643575, 39.47838939809228, 10, 174",
        "4, 2, -0.3483561201909657, 39.48155371269473, -0.3310495978325404, 39.47992312749467, 10, 174",
        "5, 1, -0.347882127992527, 39.48295200366152, -0.3314736140643575, 39.47838939809228, 10, 173",
        "5, 2, -0.3310495978325404, 39.47992312749467, -0.3483561201909657, 39.48155371269473, 10, 173",
    })
    void batteryWithoutAvoidanceMatchesSitl(int test, int drone, double lon1, double lat1, double lon2, double lat2,
                                            float speedMps, double sitlSeconds) {
        Flight f = fly(new GeoPoint(lat1, lon1, 10), new GeoPoint(lat2, lon2, 10), 5, speedMps);
        System.out.printf("battery test %d drone %d: %.1f s from AUTO to disarmed (SITL %.0f s)%n",
                test, drone, f.autoToDisarmS(), sitlSeconds);
        assertThat(f.autoToDisarmS()).isCloseTo(sitlSeconds, withPercentage(10));
    }
}
