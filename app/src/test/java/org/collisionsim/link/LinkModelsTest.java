package org.collisionsim.link;

import org.collisionsim.api.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

import java.util.SplittableRandom;
import java.util.random.RandomGenerator;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

class LinkModelsTest {

    private static final int DRAWS = 100_000;

    @Test
    void parsesEveryForm() throws InputException {
        assertThat(LinkModels.parse("unrestricted")).isEqualTo(new Unrestricted());
        assertThat(LinkModels.parse("80211a")).isEqualTo(new Wifi80211a());
        assertThat(LinkModels.parse("fixed:150")).isEqualTo(new FixedRange(150));
        assertThat(LinkModels.parse(" FIXED:12.5 ")).isEqualTo(new FixedRange(12.5));
    }

    @Test
    void theCarrierSenseChannelComesWithEitherLoss() throws InputException {
        assertThat(LinkModels.parse("csma")).isEqualTo(new CsmaLink(new ThesisLoss()));
        assertThat(LinkModels.parse("CSMA:LogDistance")).isEqualTo(new CsmaLink(LogDistanceLoss.defaults()));
        assertThat(LogDistanceLoss.defaults().senseRangeM()).isBetween(110.0, 111.0);
    }


    @Test
    void specReadsBack() throws InputException {
        for (String spec : new String[] {"unrestricted", "80211a", "fixed:150", "fixed:12.5", "csma",
                "csma:logdistance"}) {
            assertThat(LinkModels.parse(spec).spec()).isEqualTo(spec);
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "wifi", "fixed", "fixed:", "fixed:abc", "fixed:-5", "fixed:0", "fixed:NaN",
            "fixed:Infinity", "80211b", "csma:friis", "ns3:"})
    void badInputIsOneLineNamingTheOption(String spec) {
        assertThatThrownBy(() -> LinkModels.parse(spec))
                .isInstanceOf(InputException.class)
                .hasMessageStartingWith("--link: ")
                .hasMessageContaining("'" + spec + "'")
                .satisfies(e -> assertThat(e.getMessage()).doesNotContain("\n"));
    }

    @Test
    void unrestrictedDeliversAtAnyDistance() {
        RandomGenerator rng = new SplittableRandom(1);
        assertThat(new Unrestricted().delivered(1e7, rng)).isTrue();
        assertThat(new Unrestricted().delivered(0, rng)).isTrue();
    }

    @Test
    void fixedRangeDeliversStrictlyInsideTheRange() {
        RandomGenerator rng = new SplittableRandom(1);
        FixedRange link = new FixedRange(100);
        assertThat(link.delivered(99.999, rng)).isTrue();
        assertThat(link.delivered(100, rng)).isFalse();
        assertThat(link.delivered(250, rng)).isFalse();
        assertThat(link.maxRangeM()).isEqualTo(100);
    }

    @Test
    void wifiLossFollowsTheMeasuredCurve() {
        assertThat(Wifi80211a.lossProbability(0)).isZero();
        assertThat(Wifi80211a.lossProbability(850)).isCloseTo(0.41431, within(1e-4)).isLessThan(0.5);
        assertThat(Wifi80211a.lossProbability(2000)).isEqualTo(1.0);
        assertThat(Wifi80211a.lossProbability(new Wifi80211a().maxRangeM())).isCloseTo(1.0, within(1e-9));
        assertThat(new Wifi80211a().maxRangeM()).isBetween(1337.0, 1338.0);
    }

    @Test
    void wifiDrawsMatchTheProbabilityWithAFixedSeed() {
        for (double d : new double[] {100, 500, 850, 1200}) {
            double expectedLoss = Wifi80211a.lossProbability(d);
            assertThat(lossRate(new Wifi80211a(), d, 42)).as("loss at %s m", d).isCloseTo(expectedLoss, within(0.01));
        }
        assertThat(lossRate(new Wifi80211a(), 1400, 42)).isEqualTo(1.0);
    }

    @Test
    void sameSeedRepeatsTheSameDraws() {
        assertThat(lossRate(new Wifi80211a(), 850, 7)).isEqualTo(lossRate(new Wifi80211a(), 850, 7));
    }

    private static double lossRate(LinkModel link, double distanceM, long seed) {
        RandomGenerator rng = new SplittableRandom(seed);
        int lost = 0;
        for (int i = 0; i < DRAWS; i++) {
            if (!link.delivered(distanceM, rng)) {
                lost++;
            }
        }
        return lost / (double) DRAWS;
    }
}
