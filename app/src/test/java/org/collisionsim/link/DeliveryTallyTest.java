package org.collisionsim.link;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class DeliveryTallyTest {

    @Test
    void latencyPercentilesComeFromTheReceptionsTo10Microseconds() {
        DeliveryTally t = new DeliveryTally();
        for (int i = 1; i <= 100; i++) {
            t.delivered(t.attempt(10), i * 100_000L); // 0.1 ms, 0.2 ms ... 10 ms
        }
        Latency l = t.latency();
        assertThat(l.meanMs()).isCloseTo(5.05, within(1e-9));
        assertThat(l.p50Ms()).isCloseTo(5.0, within(0.011));
        assertThat(l.p90Ms()).isCloseTo(9.0, within(0.011));
        assertThat(l.p99Ms()).isCloseTo(9.9, within(0.011));
        assertThat(l.maxMs()).isEqualTo(10.0);
    }

    @Test
    void aLatencyBeyondTheHistogramStillCountsAndCapsAtTheMaximumSeen() {
        DeliveryTally t = new DeliveryTally();
        t.delivered(t.attempt(10), 1_000_000);
        t.delivered(t.attempt(10), 450_000_000); // a frame queued 0.45 s behind a busy channel
        assertThat(t.latency().p99Ms()).isEqualTo(450.0);
        assertThat(t.latency().p50Ms()).isCloseTo(1.0, within(0.011));
    }

    @Test
    void withoutReceptionsThereIsNoLatencyAndBeyondRangeIsCountedApart() {
        DeliveryTally t = new DeliveryTally();
        t.attempt(1200);
        t.beyondRange(7);
        assertThat(t.latency()).isEqualTo(Latency.NONE);
        assertThat(t.bins()).containsExactly(new DistanceBin(1000, Double.POSITIVE_INFINITY, 1, 0));
        assertThat(t.beyondRange()).isEqualTo(7);
    }

    @Test
    void airtimeLoadIsMeanAndPeakOverTheSecondsFramesWereSentIn() {
        AirtimeMeter m = new AirtimeMeter();
        assertThat(m.meanLoad()).isNaN();
        long frame = Airtime.frameNs(628, 6); // 0.9 ms
        for (int i = 0; i < 10; i++) {
            m.frame(5_000_000_000L + i * 10_000_000L, 628, 6); // ten in the first second
        }
        m.frame(7_500_000_000L, 628, 6); // one in the third
        assertThat(m.peakLoad()).isCloseTo(10 * frame / 1e9, within(1e-12));
        assertThat(m.meanLoad()).isCloseTo(11 * frame / 3 / 1e9, within(1e-12));
    }
}
