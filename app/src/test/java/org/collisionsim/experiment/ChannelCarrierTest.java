package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.collisionsim.avoidance.BeaconExchange;
import org.collisionsim.clock.ManualClock;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.link.ChannelCounters;
import org.collisionsim.link.ChannelReport;
import org.collisionsim.link.DistanceBin;
import org.collisionsim.link.LinkModel;
import org.collisionsim.link.LinkModels;
import org.collisionsim.link.CsmaLink;
import org.collisionsim.link.LogDistanceLoss;
import org.collisionsim.link.Ns3Program;
import org.collisionsim.api.Datagram;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.ResourceLock;

/** The in-memory medium over a shared channel: datagrams arrive later, stamped with the channel's time. */
class ChannelCarrierTest {

    /** The lock of the tests that start ns-3 processes in this JVM (Ns3ProcessTest says why). */
    private static final String NS3_CHILDREN = "collisionsim-ns3-children";

    private static final long MS = 1_000_000;

    @Test
    void aDatagramArrivesWhenTheChannelDeliversIt() {
        ManualClock clock = new ManualClock(1_000 * MS);
        MemoryMedium medium = medium(new CsmaLink(LogDistanceLoss.defaults()), clock);
        RadioMedium.DroneRadio one = medium.open(1, () -> at(0));
        RadioMedium.DroneRadio two = medium.open(2, () -> at(50));
        assertThat(one.send(ByteBuffer.wrap(new byte[] {1, 2, 3}))).isTrue();
        assertThat(two.receive()).isEmpty(); // still on the air
        clock.advanceMillis(5);
        List<Datagram> got = two.receive();
        assertThat(got).hasSize(1);
        assertThat(got.get(0).senderId()).isEqualTo(1);
        assertThat(got.get(0).receivedNanos()).isBetween(1_000 * MS, 1_002 * MS); // host delay + airtime
        assertThat(got.get(0).payload()).isEqualTo(ByteBuffer.wrap(new byte[] {1, 2, 3}));
        assertThat(medium.stats().delivered()).isEqualTo(1);
        assertThat(medium.stats().lostByModel()).isZero();
        ChannelReport report = medium.channelReport();
        assertThat(report.perDrone()).extracting(ChannelCounters::node).containsExactly(1, 2);
        // both directions were possible receptions 50 m apart; one happened, within the host's delay and the airtime
        assertThat(report.byDistance()).containsExactly(new DistanceBin(50, 100, 1, 1));
        assertThat(report.latency().meanMs()).isBetween(0.2, 1.3);
        one.close();
        two.close();
        assertThat(medium.channelReport().perDrone().get(1).received()).isEqualTo(1); // kept after the channel closed
    }

    @Test
    void beaconsSentAtTheSameInstantMostlySurvive() {
        ManualClock clock = new ManualClock();
        MemoryMedium medium = medium(new CsmaLink(LogDistanceLoss.defaults()), clock);
        List<RadioMedium.DroneRadio> radios = new ArrayList<>();
        for (int id = 1; id <= 5; id++) {
            double x = id * 10;
            radios.add(medium.open(id, () -> at(x)));
        }
        for (int beacon = 0; beacon < 50; beacon++) {
            clock.advanceMillis(200);
            radios.forEach(r -> r.send(ByteBuffer.allocate(628))); // every timer fires at the same nanosecond
        }
        clock.advanceMillis(200);
        radios.forEach(RadioMedium.DroneRadio::receive);
        // 50 rounds × 5 senders × 4 receivers; the host's jitter spreads the frames, the DCF defers most
        assertThat(medium.stats().delivered()).isGreaterThan(50 * 5 * 4 * 6 / 10);
    }

    @Tag("ns3")
    @ResourceLock(NS3_CHILDREN)
    @Test
    void overNs3TheProcessEndsWithTheLastRadio() throws Exception {
        Assumptions.assumeTrue(Ns3Program.installed(), "ns-3 is not installed");
        ManualClock clock = new ManualClock();
        MemoryMedium medium = medium(LinkModels.parse("ns3"), clock);
        RadioMedium.DroneRadio one = medium.open(1, () -> at(0));
        RadioMedium.DroneRadio two = medium.open(2, () -> at(50));
        one.send(ByteBuffer.allocate(100));
        clock.advanceMillis(5);
        assertThat(two.receive()).hasSize(1);
        assertThat(ns3Children()).isEqualTo(1);
        one.close();
        assertThat(ns3Children()).isEqualTo(1);
        two.close();
        assertThat(ns3Children()).isZero();
    }

    private static long ns3Children() {
        return ProcessHandle.current().children()
                .filter(p -> p.info().command().orElse("").endsWith("radio-lockstep")).count();
    }

    private static MemoryMedium medium(LinkModel link, ManualClock clock) {
        return new MemoryMedium(new BeaconExchange(link, new SplittableRandom(1)), clock, 1000);
    }

    private static UtmPoint at(double eastingM) {
        return new UtmPoint(700_000 + eastingM, 4_400_000, 10, 30, false);
    }
}
