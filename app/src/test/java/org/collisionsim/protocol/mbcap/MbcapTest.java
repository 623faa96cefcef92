package org.collisionsim.protocol.mbcap;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.api.InputException;
import org.collisionsim.api.Protocol;
import org.collisionsim.protocol.thesis.SafePoint;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class MbcapTest {

    @TempDir
    Path temp;

    private final RiskDistance risk = new RiskDistance(Duration.ofSeconds(2), 2.5, 20, 90);

    @Test
    void theRiskDistanceGrowsWithSpeedUpToTheCap() {
        assertThat(risk.metres(0)).isEqualTo(20);
        assertThat(risk.metres(5)).isCloseTo(5 * 2 + 25 / 5.0 + 20, within(1e-9));
        assertThat(risk.metres(10)).isCloseTo(60, within(1e-9));
        assertThat(risk.metres(20)).isEqualTo(90);
        assertThat(risk.metres(-1)).isEqualTo(20);
    }

    @Test
    void aDroneThatJustStoppedKeepsTheSpeedItFlewAt() {
        RecentSpeed speed = new RecentSpeed(30_000_000_000L);
        assertThat(speed.update(0, 10)).isEqualTo(10);
        assertThat(speed.update(5_000_000_000L, 0)).isEqualTo(10);
        assertThat(speed.update(29_000_000_000L, 2)).isEqualTo(10);
        assertThat(speed.update(31_000_000_000L, 1)).isEqualTo(2);
        assertThat(speed.update(62_000_000_000L, 0)).isEqualTo(0);
    }

    /** A route turning 90° at (100, 0): the controller cuts the corner, so a point inside it is not safe. */
    @Test
    void aSafePointKeepsClearOfTheSmoothedCorner() {
        List<UtmPoint> route = List.of(at(0, 0), at(100, 0), at(100, 100));
        UtmPoint insideTheTurn = at(93, 7);
        SafePoint thesis = new SafePoint(6);
        SafePoint mbcap = new SafePoint(6, 15);
        assertThat(thesis.isOnRoute(insideTheTurn, route)).as("7 m from both legs").isFalse();
        assertThat(mbcap.isOnRoute(insideTheTurn, route)).as("on the chord from (85,0) to (100,15)").isTrue();
        UtmPoint p = mbcap.find(insideTheTurn, route).orElseThrow();
        assertThat(mbcap.isOnRoute(p, route)).isFalse();
        // (100,0)-(85,0)-(100,15): the chord's line is x - y = 85
        assertThat(Math.abs(p.eastingM() - p.northingM() - 85) / Math.sqrt(2)).isGreaterThanOrEqualTo(6);
    }

    @Test
    void itsParametersAreTheThesisOnesWithItsDefaultsAndItsOwn() throws Exception {
        MbcapFactory f = new MbcapFactory();
        Protocol p = f.configure(null);
        assertThat(p.parameters()).containsEntry("beacon.horizonMs", "10000").containsEntry("safe.distanceM", "6")
                .containsEntry("risk.reactionTimeMs", "2000").containsEntry("beacon.periodMs", "200");
        Path file = temp.resolve("mbcap.properties");
        Files.writeString(file, "risk.decelerationMps2 = 0\n");
        try {
            f.configure(file);
        } catch (InputException e) {
            assertThat(e.getMessage()).isEqualTo(file + ":1: risk.decelerationMps2: must be [0.1, 20], got 0");
            return;
        }
        throw new AssertionError("a zero deceleration was accepted");
    }

    private static UtmPoint at(double x, double y) {
        return new UtmPoint(x, y, 20, 30, false);
    }
}
