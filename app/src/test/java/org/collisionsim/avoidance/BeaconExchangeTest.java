package org.collisionsim.avoidance;

import org.collisionsim.clock.ManualClock;
import org.collisionsim.link.ChannelCounters;
import org.collisionsim.link.ChannelReport;
import org.collisionsim.link.DistanceBin;
import org.collisionsim.link.FixedRange;
import org.collisionsim.link.LinkModel;
import org.collisionsim.link.Unrestricted;
import org.collisionsim.link.Wifi80211a;
import org.collisionsim.api.Datagram;
import org.junit.jupiter.api.Test;

import java.nio.ByteBuffer;
import java.util.List;
import java.util.SplittableRandom;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

class BeaconExchangeTest {

    private final ManualClock clock = new ManualClock();

    /** A frame of drone {@code id} at (x, y), its payload the number {@code seq}. */
    private static RadioFrame frame(int id, int seq, double x, double y) {
        return new RadioFrame((short) id, true, (float) x, (float) y, 20f, RadioFrame.BROADCAST,
                ByteBuffer.allocate(4).putInt(seq).array());
    }

    private static BeaconExchange exchange(LinkModel link) {
        return new BeaconExchange(link, new SplittableRandom(1));
    }

    private static List<String> heard(List<Datagram> taken) {
        return taken.stream().map(d -> d.senderId() + ":" + d.payload().getInt(0)).toList();
    }

    @Test
    void everyOtherKnownDroneReceivesEveryFrameOnce() {
        BeaconExchange ex = exchange(new Unrestricted());
        ex.receive(frame(1, 0, 0, 0), clock.nanos());
        ex.receive(frame(2, 0, 5000, 0), clock.nanos());
        ex.receive(frame(3, 0, 0, 9000), clock.nanos());
        ex.receive(frame(1, 1, 10, 0), clock.nanos());

        assertThat(heard(ex.take(2))).containsExactly("3:0", "1:1");
        assertThat(ex.take(2)).as("taken once").isEmpty();
        // Drone 1 sent first, before anyone else was known: it has 2 and 3 only from their later frames.
        assertThat(heard(ex.take(1))).containsExactly("2:0", "3:0");
        assertThat(heard(ex.take(3))).containsExactly("1:1");
        assertThat(ex.take(99)).isEmpty();
        assertThat(ex.stats()).isEqualTo(new BeaconExchange.Stats(4, 0 + 1 + 2 + 2, 5, 0, 0, 0, 0));
    }

    /**
     * The report a per-beacon model gets: each drone's receptions and losses add up to the exchange's counters,
     * each possible reception is binned by its distance (the ones beyond the range are counted apart), and the
     * latency is 0.
     */
    @Test
    void theReportCountsEveryPossibleReceptionOnceAtItsReceiver() {
        BeaconExchange ex = exchange(new FixedRange(100));
        ex.receive(frame(1, 0, 0, 0), clock.nanos());      // nobody else has a fix: no possible reception
        ex.receive(frame(2, 0, 60, 0), clock.nanos());     // 1 hears it at 60 m
        ex.receive(frame(3, 0, 1000, 0), clock.nanos());   // 1 and 2 are beyond 100 m, in cells not looked at
        ex.receive(frame(1, 1, 0, 0), clock.nanos());      // 2 hears it; 3 is beyond range
        ex.receive(frame(3, 1, 130, 0), clock.nanos());    // 3 moved next to both: 2 at 70 m, 1 at 130 m (lost)

        ChannelReport r = ex.report();
        assertThat(r.shared()).isFalse();
        assertThat(r.perDrone()).containsExactly(
                new ChannelCounters(1, 2, 1, 2, 0, 0),
                new ChannelCounters(2, 1, 2, 1, 0, 0),
                new ChannelCounters(3, 2, 0, 1, 0, 0));
        long received = r.perDrone().stream().mapToLong(ChannelCounters::received).sum();
        long lost = r.perDrone().stream().mapToLong(ChannelCounters::lostByPropagation).sum();
        assertThat(received).isEqualTo(ex.stats().delivered());
        assertThat(lost).isEqualTo(ex.stats().lostByModel());
        assertThat(received + lost).isEqualTo(ex.stats().decisions());
        assertThat(r.byDistance()).containsExactly(new DistanceBin(50, 100, 3, 3), new DistanceBin(100, 150, 1, 0));
        assertThat(r.beyondRange()).isEqualTo(3);
        assertThat(r.latency().p99Ms()).isZero();
        assertThat(r.meanLoad()).isPositive(); // five 4-byte frames within one second
    }

    /** A datagram to one drone: only its reception is judged, and only it keeps the datagram. */
    @Test
    void aFrameForOneDroneReachesThatDroneAlone() {
        BeaconExchange ex = exchange(new FixedRange(100));
        ex.receive(frame(1, 0, 0, 0), clock.nanos());
        ex.receive(frame(2, 0, 10, 0), clock.nanos());
        ex.receive(frame(3, 0, 0, 10), clock.nanos());
        ex.take(1);
        ex.take(2);
        ex.take(3);
        BeaconExchange.Stats before = ex.stats();
        ex.receive(new RadioFrame((short) 1, true, 0, 0, 20f, (short) 3, ByteBuffer.allocate(4).putInt(7).array()),
                clock.nanos());
        // to a drone out of range (150 m away) and to one the medium has never heard of: judged and lost, or not judged
        ex.receive(new RadioFrame((short) 2, true, 160, 0, 20f, (short) 1, ByteBuffer.allocate(4).putInt(8).array()),
                clock.nanos());
        ex.receive(new RadioFrame((short) 1, true, 0, 0, 20f, (short) 9, ByteBuffer.allocate(4).putInt(9).array()),
                clock.nanos());

        assertThat(heard(ex.take(3))).containsExactly("1:7");
        assertThat(ex.take(2)).isEmpty();
        assertThat(ex.take(1)).isEmpty();
        BeaconExchange.Stats after = ex.stats();
        assertThat(after.beacons() - before.beacons()).isEqualTo(3);
        assertThat(after.decisions() - before.decisions()).as("one reception judged per addressed frame").isEqualTo(2);
        assertThat(after.delivered() - before.delivered()).isEqualTo(1);
        assertThat(after.lostByModel() - before.lostByModel()).isEqualTo(1);
    }

    @Test
    void aDatagramCarriesItsArrivalTimeAndTheSendersBytes() {
        BeaconExchange ex = exchange(new Unrestricted());
        ex.receive(frame(2, 0, 0, 0), clock.nanos());
        clock.advanceMillis(1500);
        ex.receive(frame(1, 42, 10, 0), clock.nanos());
        Datagram d = ex.take(2).get(0);
        assertThat(d.senderId()).isEqualTo(1);
        assertThat(d.receivedNanos()).isEqualTo(1_500_000_000L);
        assertThat(d.payload().remaining()).isEqualTo(4);
        assertThat(d.payload().isReadOnly()).isTrue();
    }

    @Test
    void fixedRangeDecidesOnTheSenderReceiverDistanceAndFollowsMovingDrones() {
        BeaconExchange ex = exchange(new FixedRange(100));
        ex.receive(frame(1, 0, 0, 0), clock.nanos());
        ex.receive(frame(2, 0, 99, 0), clock.nanos());
        ex.receive(frame(3, 0, 0, 150), clock.nanos());
        assertThat(heard(ex.take(1))).containsExactly("2:0");
        assertThat(ex.take(3)).isEmpty();

        // Drone 3 flies across many grid cells to sit beside drone 2.
        ex.receive(frame(3, 1, 150, 20), clock.nanos());
        assertThat(heard(ex.take(2))).containsExactly("3:1");
        // Drone 1 flies far away: out of everyone's range now, across a cell border.
        ex.receive(frame(1, 1, -5000, -5000), clock.nanos());
        assertThat(ex.take(2)).isEmpty();
        BeaconExchange.Stats s = ex.stats();
        assertThat(s.decisions()).isEqualTo(s.delivered() + s.lostByModel()).isEqualTo(0 + 1 + 2 + 2 + 2);
        assertThat(s.delivered()).isEqualTo(1 + 0 + 1);
    }

    @Test
    void wifiLossMatchesTheModelAt850Metres() {
        BeaconExchange ex = exchange(new Wifi80211a());
        ex.receive(frame(2, 0, 850, 0), clock.nanos());
        int rounds = 20_000;
        int heard = 0;
        for (int seq = 0; seq < rounds; seq++) {
            ex.receive(frame(1, seq, 0, 0), clock.nanos());
            heard += ex.take(2).size();
        }
        assertThat(1 - heard / (double) rounds).isCloseTo(Wifi80211a.lossProbability(850), within(0.015));
        assertThat(ex.stats().lostByModel()).isEqualTo(rounds - heard + 0);
    }

    @Test
    void wifiNeverDeliversBeyondTotalLoss() {
        BeaconExchange ex = exchange(new Wifi80211a());
        ex.receive(frame(2, 0, 1400, 0), clock.nanos());
        for (int seq = 0; seq < 1000; seq++) {
            ex.receive(frame(1, seq, 0, 0), clock.nanos());
        }
        assertThat(ex.take(2)).isEmpty();
        assertThat(ex.stats().lostByModel()).isEqualTo(1000);
    }

    @Test
    void aFrameWithoutPositionReachesNobodyUntilItsSenderIsPlaced() {
        BeaconExchange ex = exchange(new Unrestricted());
        ex.receive(frame(2, 0, 0, 0), clock.nanos());
        ex.receive(new RadioFrame((short) 1, false, 0, 0, 0, RadioFrame.BROADCAST, new byte[0]), clock.nanos());
        assertThat(ex.take(2)).isEmpty();
        assertThat(ex.stats().lostByModel()).isEqualTo(1);
    }

    @Test
    void anInboxNobodyEmptiesKeepsItsNewestDatagrams() {
        BeaconExchange ex = exchange(new Unrestricted());
        ex.receive(frame(2, 0, 0, 0), clock.nanos());
        int extra = 10;
        for (int seq = 0; seq < BeaconExchange.INBOX_LIMIT + extra; seq++) {
            ex.receive(frame(1, seq, 10, 0), clock.nanos());
        }
        List<String> kept = heard(ex.take(2));
        assertThat(kept).hasSize(BeaconExchange.INBOX_LIMIT);
        assertThat(kept.get(0)).isEqualTo("1:" + extra);
        assertThat(ex.stats().overflowed()).isEqualTo(extra);
    }

    @Test
    void malformedDatagramsAreCounted() {
        BeaconExchange ex = exchange(new Unrestricted());
        ex.countMalformed();
        ex.countMalformed();
        assertThat(ex.stats().malformed()).isEqualTo(2);
    }
}
