package org.collisionsim.mission;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.geo.Geodesy;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The encounter generator: seeded, within its parameters, and written as a folder the loader reads back. */
class RandomScenarioTest {

    private static final GeoPoint CENTER = new GeoPoint(39.48, -0.341, 0);

    @TempDir
    Path temp;

    private static RandomScenario scenario(int drones, double windowS, long seed) {
        return new RandomScenario(drones, CENTER, 100, 600, 5, 10, windowS, 30, seed);
    }

    @Test
    void theSameSeedGivesTheSameRoutesAndAnotherSeedOthers() {
        assertThat(scenario(5, 20, 7).generate()).isEqualTo(scenario(5, 20, 7).generate());
        assertThat(scenario(5, 20, 7).generate()).isNotEqualTo(scenario(5, 20, 8).generate());
    }

    @Test
    void everyRouteCrossesTheCommonAreaAtItsPlannedTimeWithinTheWindow() {
        for (long seed = 1; seed <= 20; seed++) {
            List<RandomScenario.Route> routes = scenario(6, 30, seed).generate();
            assertThat(routes).hasSize(6);
            double lead = 600.0 / 10;
            for (RandomScenario.Route r : routes) {
                assertThat(r.speedMps()).isBetween(5.0, 10.0);
                assertThat(r.arrivalS()).isBetween(lead, lead + 30);
                // the crossing point is the route's midpoint, reached after arrivalS at the mission speed
                GeoPoint mid = new GeoPoint((r.start().latDeg() + r.end().latDeg()) / 2,
                        (r.start().lonDeg() + r.end().lonDeg()) / 2, 0);
                assertThat(Geodesy.horizontalDistanceM(mid, CENTER)).isLessThanOrEqualTo(50.5);
                // planned in UTM metres: near a zone's edge they differ from the ground's by a few tenths of a %
                assertThat(Geodesy.horizontalDistanceM(r.start(), mid)).isCloseTo(r.speedMps() * r.arrivalS(),
                        within(r.speedMps() * r.arrivalS() * 0.005));
            }
            for (int i = 0; i < routes.size(); i++) {
                for (int j = i + 1; j < routes.size(); j++) {
                    assertThat(Geodesy.horizontalDistanceM(routes.get(i).start(), routes.get(j).start()))
                            .isGreaterThanOrEqualTo(30 - 0.1);
                }
            }
        }
    }

    @Test
    void aZeroWindowBringsEveryDroneToTheAreaAtOnce() {
        for (RandomScenario.Route r : scenario(4, 0, 3).generate()) {
            assertThat(r.arrivalS()).isEqualTo(60.0);
        }
    }

    @Test
    void startingPointsThatCannotBeKeptApartAreRefused() {
        RandomScenario crowded = new RandomScenario(50, CENTER, 0, 10, 5, 5, 0, 30, 1);
        assertThatThrownBy(crowded::generate).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("cannot place 50 starting points");
    }

    @Test
    void theWrittenFolderLoadsAsAScenarioWithTheSameRoutesAndSpeeds() throws Exception {
        RandomScenario g = scenario(3, 10, 11);
        List<ScenarioWriter.DronePath> paths = new ArrayList<>();
        for (RandomScenario.Route r : g.generate()) {
            paths.add(new ScenarioWriter.DronePath(List.of(r.start(), r.end()), r.speedMps(), "a & b <c>"));
        }
        Path folder = temp.resolve("enc");
        new ScenarioWriter().write(folder, "enc", g.describe(), paths);

        Scenario s = new ScenarioLoader().load(folder, 5, null);
        assertThat(s.droneCount()).isEqualTo(3);
        for (int id = 1; id <= 3; id++) {
            ScenarioWriter.DronePath p = paths.get(id - 1);
            assertThat(s.speedMps(id)).isCloseTo(p.speedMps(), within(0.005));
            List<MissionItem> wps = s.mission(id).waypoints();
            assertThat(wps).hasSize(2);
            assertThat(Geodesy.horizontalDistanceM(wps.get(1).position(), p.waypoints().get(1))).isLessThan(0.01);
        }
    }
}
