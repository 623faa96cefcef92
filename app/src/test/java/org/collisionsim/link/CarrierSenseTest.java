package org.collisionsim.link;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.offset;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class CarrierSenseTest {

    private static final int BEACON_BYTES = 28 + 50 * 12; // the thesis' beacon with 50 points
    private static final long MS = 1_000_000;

    @Test
    void airtimeIsPreamblePlusWholeSymbols() {
        // 100 + 36 bytes: 22 + 1088 bits in 47 symbols of 24 bits
        assertThat(Airtime.frameNs(100, 6)).isEqualTo(20_000 + 47 * 4_000);
        assertThat(Airtime.frameNs(1500, 6)).isEqualTo(20_000 + 513 * 4_000);
        assertThat(Airtime.frameNs(1500, 54)).isEqualTo(20_000 + 57 * 4_000);
    }

    @Test
    void aFrameOnAnIdleChannelArrivesAfterItsAirtime() {
        CarrierSense ch = oneFrameOver(50);
        assertThat(ch.advance(MS + Airtime.frameNs(100, 6) - 1)).isEmpty();
        List<Reception> got = ch.advance(2 * MS);
        assertThat(got).hasSize(1);
        assertThat(got.get(0).receiver()).isEqualTo(1);
        assertThat(got.get(0).frameId()).isEqualTo(7);
        assertThat(got.get(0).atNanos()).isEqualTo(MS + Airtime.frameNs(100, 6));
        assertThat(got.get(0).powerDbm()).isCloseTo(-71.6, offset(0.1));
        assertThat(ch.counters()).containsExactly(new ChannelCounters(0, 1, 0, 0, 0, 0),
                new ChannelCounters(1, 0, 1, 0, 0, 0));
    }

    @Test
    void beyondTheRangeAFrameIsLostByPropagation() {
        CarrierSense ch = oneFrameOver(150);
        assertThat(ch.advance(10 * MS)).isEmpty();
        assertThat(ch.counters().get(1)).isEqualTo(new ChannelCounters(1, 0, 0, 1, 0, 0));
    }

    @Test
    void framesSentAtTheSameInstantCollideEverywhere() {
        CarrierSense ch = triangle();
        ch.advance(MS);
        ch.transmit(0, 1, 100);
        ch.transmit(1, 2, 100);
        assertThat(ch.advance(10 * MS)).isEmpty();
        List<ChannelCounters> c = ch.counters();
        assertThat(c.get(0).lostByCollision()).isEqualTo(1); // it was sending when node 1's frame came
        assertThat(c.get(1).lostByCollision()).isEqualTo(1);
        assertThat(c.get(2).lostByCollision()).isEqualTo(2);
    }

    @Test
    void aFrameThatFindsTheChannelBusyWaitsDifsAndABackoff() {
        CarrierSense ch = triangle();
        ch.advance(MS);
        ch.transmit(0, 1, BEACON_BYTES);
        long firstEnd = MS + Airtime.frameNs(BEACON_BYTES, 6);
        ch.advance(MS + 100_000);
        ch.transmit(1, 2, BEACON_BYTES);
        List<Reception> got = ch.advance(20 * MS);
        List<Reception> atNode2 = got.stream().filter(r -> r.receiver() == 2).toList();
        assertThat(atNode2).extracting(Reception::frameId).containsExactly(1L, 2L);
        long secondStart = atNode2.get(1).atNanos() - Airtime.frameNs(BEACON_BYTES, 6);
        assertThat(secondStart).isBetween(firstEnd + Airtime.DIFS_NS,
                firstEnd + Airtime.DIFS_NS + Airtime.CW_MIN_SLOTS * Airtime.SLOT_NS);
        assertThat((secondStart - firstEnd - Airtime.DIFS_NS) % Airtime.SLOT_NS).isZero();
        assertThat(ch.counters().get(1).deferred()).isEqualTo(1);
        assertThat(ch.counters().get(2).lostByCollision()).isZero();
    }

    @Test
    void framesWaitingBehindAnotherDrawTheirOwnBackoffEveryRound() {
        CarrierSense ch = triangle();
        int rounds = 40;
        for (int i = 1; i <= rounds; i++) {
            ch.advance(i * 200 * MS);
            ch.transmit(0, 3 * i, BEACON_BYTES);
            ch.advance(i * 200 * MS + 100_000);
            ch.transmit(1, 3 * i + 1, BEACON_BYTES);
            ch.transmit(2, 3 * i + 2, BEACON_BYTES);
        }
        ch.advance((rounds + 1) * 200 * MS);
        // 1 and 2 collide only when they draw the same slot (1 in 16), not every round once their first backoff ran out
        assertThat(ch.counters().get(0).lostByCollision()).isLessThan(2 * rounds / 8);
        assertThat(ch.counters().get(1).deferred()).isEqualTo(rounds);
    }

    @Test
    void hiddenTerminalsCollideAtTheNodeBetweenThem() {
        // 0 and 2 are 200 m apart, beyond the 111 m range: neither defers to the other; 1 is between them
        CarrierSense ch = channel(3);
        ch.place(0, 0, 0, 10);
        ch.place(1, 100, 0, 10);
        ch.place(2, 200, 0, 10);
        ch.advance(MS);
        ch.transmit(0, 1, BEACON_BYTES);
        ch.advance(MS + 50_000);
        ch.transmit(2, 2, BEACON_BYTES);
        assertThat(ch.advance(20 * MS)).isEmpty();
        assertThat(ch.counters().get(1).lostByCollision()).isEqualTo(2);
        assertThat(ch.counters().get(2).deferred()).isZero();
    }

    @Test
    void theSameSeedGivesTheSameReceptions() {
        assertThat(contention(20, 1)).isEqualTo(contention(20, 1));
        assertThat(contention(20, 1)).isNotEqualTo(contention(20, 2));
    }

    @Test
    void contentionGrowsWithTheNumberOfDrones() {
        double two = deliveryRatio(2);
        double hundred = deliveryRatio(100);
        assertThat(two).isGreaterThan(0.99);
        assertThat(hundred).isLessThan(two).isGreaterThan(0.1);
    }

    @Test
    void aThousandDronesOverAKilometreRunCheaply() {
        long t0 = System.nanoTime();
        List<Reception> got = contention(1000, 3, 1000, 2_000 * MS);
        assertThat(got).isNotEmpty();
        assertThat((System.nanoTime() - t0) / 1e9).as("wall seconds for 2 simulated s").isLessThan(30);
    }

    private static double deliveryRatio(int drones) {
        int received = contention(drones, 5).size();
        long possible = (long) drones * (drones - 1) * 5; // one second at 5 Hz, everyone within range
        return received / (double) possible;
    }

    private static List<Reception> contention(int drones, long seed) {
        return contention(drones, seed, 60, 1_000 * MS);
    }

    /** {@code drones} hovering within {@code areaM} beaconing at 5 Hz with random phases, for {@code forNanos}. */
    private static List<Reception> contention(int drones, long seed, double areaM, long forNanos) {
        CarrierSense ch = new CarrierSense(drones, LogDistanceLoss.defaults(), 6, seed);
        SplittableRandom place = new SplittableRandom(seed);
        long[] phase = new long[drones];
        for (int i = 0; i < drones; i++) {
            ch.place(i, place.nextDouble(areaM), place.nextDouble(areaM), 10);
            phase[i] = place.nextLong(200 * MS);
        }
        List<Reception> all = new ArrayList<>();
        long id = 0;
        for (long t = 0; t < forNanos; t += MS) {
            all.addAll(ch.advance(t));
            for (int i = 0; i < drones; i++) {
                if (t % (200 * MS) == phase[i] / MS * MS) {
                    ch.transmit(i, id++, BEACON_BYTES);
                }
            }
        }
        all.addAll(ch.advance(forNanos + 100 * MS));
        return all;
    }

    /** Node 0 sends frame 7 of 100 bytes at 1 ms to node 1, {@code distanceM} away. */
    private static CarrierSense oneFrameOver(double distanceM) {
        CarrierSense ch = channel(2);
        ch.place(0, 0, 0, 10);
        ch.place(1, distanceM, 0, 10);
        ch.advance(MS);
        ch.transmit(0, 7, 100);
        return ch;
    }

    /** Three nodes 25 to 30 m apart: each hears and senses the two others. */
    private static CarrierSense triangle() {
        CarrierSense ch = channel(3);
        ch.place(0, 0, 0, 10);
        ch.place(1, 30, 0, 10);
        ch.place(2, 15, 20, 10);
        return ch;
    }

    private static CarrierSense channel(int nodes) {
        return new CarrierSense(nodes, LogDistanceLoss.defaults(), 6, 1);
    }
}
