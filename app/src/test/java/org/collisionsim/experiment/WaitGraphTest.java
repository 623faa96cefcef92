package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Map;
import org.collisionsim.report.Waits;
import org.junit.jupiter.api.Test;

/** The run's waits from sampled views: who waited for whom, the longest chain, the risk episodes. */
class WaitGraphTest {

    private static WaitGraph.Sample held(int id, int forId, String state) {
        return new WaitGraph.Sample(id, true, forId, state);
    }

    private static WaitGraph.Sample flying(int id, String state) {
        return new WaitGraph.Sample(id, false, -1, state);
    }

    @Test
    void chainsCountTheirDronesOnceEvenInACycle() {
        assertThat(WaitGraph.longestChain(Map.of())).isZero();
        assertThat(WaitGraph.longestChain(Map.of(1, 2))).isEqualTo(2);
        assertThat(WaitGraph.longestChain(Map.of(1, 2, 2, 3, 4, 3))).isEqualTo(3);
        assertThat(WaitGraph.longestChain(Map.of(1, 2, 2, 1))).isEqualTo(2);
        assertThat(WaitGraph.longestChain(Map.of(5, 1, 1, 2, 2, 3, 3, 1))).isEqualTo(4);
    }

    @Test
    void heldDronesWaitForTheDroneTheirViewNamesAndEveryEntryIntoRiskIsAnEpisode() {
        WaitGraph g = new WaitGraph(0.2);
        g.sample(List.of(flying(1, "NORMAL"), flying(2, "NORMAL"), flying(3, "NORMAL")));
        for (int i = 0; i < 10; i++) {
            // 1 stands still for 2, which stands still for 3; 3 passes by (not held)
            g.sample(List.of(held(1, 2, "STAND_STILL"), held(2, 3, "STAND_STILL"),
                    new WaitGraph.Sample(3, false, 2, "PASSING_BY")));
        }
        g.sample(List.of(flying(1, "NORMAL"), flying(2, "NORMAL"), flying(3, "NORMAL")));
        g.sample(List.of(held(1, 3, "GO_ON_PLEASE"), flying(2, "NORMAL"), flying(3, "NORMAL")));
        Waits w = g.result();
        assertThat(w.edges()).containsExactly(new Waits.Edge(1, 2, 2.0), new Waits.Edge(2, 3, 2.0),
                new Waits.Edge(1, 3, 0.2));
        assertThat(w.longestChain()).isEqualTo(3);
        assertThat(w.riskEpisodes()).containsExactly(Map.entry(1, 2), Map.entry(2, 1), Map.entry(3, 1));
        assertThat(w.totalRiskEpisodes()).isEqualTo(4);
    }
}
