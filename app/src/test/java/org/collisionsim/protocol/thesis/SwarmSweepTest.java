package org.collisionsim.protocol.thesis;

import static org.assertj.core.api.Assertions.assertThat;
import static org.collisionsim.protocol.thesis.Fixtures.utm;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * Issue 8's property, in process: random encounters of 3 to 6 drones ({@link SwarmSimulation}), all crossing a 40 m
 * square around the origin at once, at 5 to 10 m/s from 150 to 300 m away, on random headings. None may collide,
 * and none may land: seeds 3 and 47 (6 drones) ended in a ring of hovering drones until the yielding drones moved off
 * every route they block and hovering drones were kept at the safe distance (docs/protocol.md, "More than two
 * drones"; docs/validation.md the figures).
 */
class SwarmSweepTest {

    private static final int SEEDS = 100;

    @Test
    void randomEncountersOfThreeToSixDronesNeverCollide() {
        List<String> collided = new ArrayList<>();
        List<String> landed = new ArrayList<>();
        for (int seed = 1; seed <= SEEDS; seed++) {
            SwarmSimulation sim = encounter(seed, 3 + seed % 4).run(900);
            String name = "seed " + seed + ": " + sim.report();
            if (sim.minDistanceM() <= SwarmSimulation.CONFIG.collisionDistanceM()) {
                collided.add(name);
            }
            if (sim.drones().stream().anyMatch(d -> d.detector.state() == ProtocolState.EMERGENCY_LAND)) {
                landed.add(name);
            }
        }
        assertThat(collided).isEmpty();
        assertThat(landed).isEmpty();
    }

    private static SwarmSimulation encounter(int seed, int drones) {
        Random rnd = new Random(seed);
        SwarmSimulation sim = new SwarmSimulation();
        for (int id = 1; id <= drones; id++) {
            double heading = rnd.nextDouble() * 2 * Math.PI;
            double speedMps = 5 + 5 * rnd.nextDouble();
            double east = rnd.nextDouble() * 40 - 20;
            double north = rnd.nextDouble() * 40 - 20;
            double halfM = 30 * speedMps; // all reach the square after 30 s
            double dx = halfM * Math.cos(heading);
            double dy = halfM * Math.sin(heading);
            sim.add(id, speedMps, utm(east - dx, north - dy), utm(east + dx, north + dy));
        }
        return sim;
    }
}
