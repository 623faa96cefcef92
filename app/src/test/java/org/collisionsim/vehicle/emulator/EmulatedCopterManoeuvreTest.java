package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Percentage.withPercentage;

import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.common.MavFrame;
import io.dronefleet.mavlink.common.MissionItem;
import io.dronefleet.mavlink.common.RcChannelsOverride;
import java.util.List;
import java.util.function.BooleanSupplier;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.mavlink.CopterMode;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The avoidance manoeuvres (stop, move aside, resume; SPEC §6) against ArduCopter V3.5.7 SITL, flown the way the
 * SITL measurement flew them (docs/emulator-fidelity.md, "Avoidance manoeuvres"): take off, AUTO north along a 3 km
 * leg at the given DO_CHANGE_SPEED, at full speed throttle 1500 override (every 0.5 s) + LOITER, GUIDED go-to 10 m
 * east, release the override + AUTO; then BRAKE at full speed and LAND.
 */
class EmulatedCopterManoeuvreTest {

    /** Flies the manoeuvres on one emulated copter; positions are metres north/east of home. */
    private static final class Flight {
        final CopterHarness h = new CopterHarness(CopterHarness.HOME, EmulatorOptions.arduCopter357());
        boolean override;
        double lastOverrideS = -1;

        double north() {
            return h.northM();
        }

        double east() {
            return h.eastM();
        }

        double speed() {
            return h.state().groundSpeedMps();
        }

        double seconds() {
            return h.clock.nanos() / 1e9;
        }

        void rc(int throttle) {
            h.send(RcChannelsOverride.builder().targetSystem(1).targetComponent(1).chan3Raw(throttle).build());
            lastOverrideS = seconds();
        }

        /** Seconds until the condition holds, re-sending the throttle override every 0.5 s while it is on. */
        double until(BooleanSupplier condition, double maxSeconds) {
            return h.advanceUntil(() -> {
                if (override && seconds() - lastOverrideS >= 0.5) {
                    rc(1500);
                }
                return condition.getAsBoolean();
            }, maxSeconds);
        }

        void guidedGoTo(double north, double east, double altM) {
            GeoPoint p = h.at(north, east, altM);
            h.send(MissionItem.builder().targetSystem(1).targetComponent(1).seq(0)
                    .frame(MavFrame.MAV_FRAME_GLOBAL_RELATIVE_ALT).command(MavCmd.MAV_CMD_NAV_WAYPOINT).current(2)
                    .x((float) p.latDeg()).y((float) p.lonDeg()).z((float) altM).build());
        }
    }

    /** Figures of one run; distances along the leg from where the command was given. */
    record Result(double stopS, double stopM, double restM, double altChangeM, double goToS, double resumeTo5S,
                  double resumeTo9S, double resumeTo95S, double brakeS, double brakeM, double landS) {
    }

    static Result fly(double altM, float speedMps) {
        Flight f = new Flight();
        CopterHarness h = f.h;
        h.readyAndTakeOff(altM);
        f.until(() -> h.state().relativeAltM() >= altM - 0.1, 30);
        f.until(() -> false, 2);
        GeoPoint far = h.at(3000, 0, altM);
        h.upload(List.of(CopterHarness.waypoint(0, CopterHarness.HOME), CopterHarness.waypoint(1, far)));
        h.command(MavCmd.MAV_CMD_DO_CHANGE_SPEED, 1, speedMps, 0);
        h.setCurrent(1);
        h.setMode(CopterMode.AUTO);
        f.until(() -> f.speed() >= 0.99 * speedMps, 90);
        f.until(() -> false, 5);

        double n0 = f.north();
        f.override = true;
        f.rc(1500);
        h.setMode(CopterMode.LOITER);
        double[] alt = {altM, altM};
        double stopS = f.until(() -> {
            alt[0] = Math.min(alt[0], h.state().relativeAltM());
            alt[1] = Math.max(alt[1], h.state().relativeAltM());
            return f.seconds() > 0 && f.speed() < 0.3 && f.north() > n0 + 1;
        }, 60);
        double stopM = f.north() - n0;
        f.until(() -> false, 5);
        double restM = f.north() - n0;

        h.setMode(CopterMode.GUIDED);
        f.until(() -> false, 1);
        double tn = f.north();
        double te = f.east() + 10;
        f.guidedGoTo(tn, te, altM);
        double goToS = f.until(() -> Math.hypot(f.north() - tn, f.east() - te) < 1 && f.speed() < 0.3, 60);
        f.until(() -> false, 5);

        f.override = false;
        f.rc(0);
        h.setMode(CopterMode.AUTO);
        double to5 = f.until(() -> f.speed() >= 0.5 * speedMps, 60);
        double to9 = to5 + f.until(() -> f.speed() >= 0.9 * speedMps, 60);
        double to95 = to9 + f.until(() -> f.speed() >= 0.95 * speedMps, 60);
        f.until(() -> f.speed() >= 0.99 * speedMps, 90);
        f.until(() -> false, 10);

        double b0 = f.north();
        h.setMode(CopterMode.BRAKE);
        double brakeS = f.until(() -> f.speed() < 0.3 && f.north() > b0 + 1, 30);
        double brakeM = f.north() - b0;
        f.until(() -> false, 5);

        h.setMode(CopterMode.LAND);
        double landS = f.until(() -> !h.state().armed(), 200);
        return new Result(stopS, stopM, restM, alt[1] - alt[0], goToS, to5, to9, to95, brakeS, brakeM, landS);
    }

    /** SITL 3.5.7 figures (the measurement in docs/emulator-fidelity.md); windows ±15 % unless noted. */
    @ParameterizedTest(name = "take-off {0} m, {1} m/s")
    @CsvSource({
        // alt, speed, stop s, stop m, rest m, go-to s, resume 50 % s, 90 % s, 95 % s, brake s, brake m, land s
        "5,  10, 3.6, 15.7, 13.3, 8.6, 6.6, 16.8, 21.8, 1.8, 11.2, 12.8",
        "20, 10, 3.4, 14.2, 12.0, 8.6, 6.8, 17.0, 22.4, 2.0, 11.7, 31.4",
        "5,  5,  5.0, 10.9, 10.4, 8.4, 3.8, 9.2, 11.0, 2.0, 6.3, 12.4",
    })
    void manoeuvresMatchSitl(double altM, float speedMps, double stopS, double stopM, double restM, double goToS,
                             double to5S, double to9S, double to95S, double brakeS, double brakeM, double landS) {
        Result r = fly(altM, speedMps);
        System.out.printf("manoeuvres %.0f m %.0f m/s: %s%n", altM, speedMps, r);
        assertThat(r.stopS()).isCloseTo(stopS, withPercentage(15));
        assertThat(r.stopM()).isCloseTo(stopM, withPercentage(15));
        assertThat(r.restM()).isCloseTo(restM, withPercentage(15));
        assertThat(r.altChangeM()).isLessThan(0.2);
        assertThat(r.goToS()).isCloseTo(goToS, withPercentage(15));
        assertThat(r.resumeTo5S()).isCloseTo(to5S, withPercentage(15));
        assertThat(r.resumeTo9S()).isCloseTo(to9S, withPercentage(15));
        assertThat(r.resumeTo95S()).isCloseTo(to95S, withPercentage(15));
        // BRAKE is not used by the protocol: a looser window
        assertThat(r.brakeM()).isCloseTo(brakeM, withPercentage(25));
        assertThat(r.landS()).isCloseTo(landS, withPercentage(15));
    }
}
