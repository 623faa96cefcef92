package org.collisionsim.protocol.thesis;

import org.collisionsim.clock.ManualClock;
import org.collisionsim.api.Datagram;
import org.junit.jupiter.api.Test;

import java.nio.ByteBuffer;
import java.time.Duration;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** The beacons a drone holds: what was BeaconExchange's inbox before the radio carried any payload. */
class BeaconInboxTest {

    private final ManualClock clock = new ManualClock();
    private final BeaconInbox inbox = new BeaconInbox(Duration.ofSeconds(10));

    private Datagram beacon(int id, int seq) {
        Beacon b = new Beacon((short) id, (short) 0, seq, ProtocolState.NORMAL, (short) -1, 10f, 0,
                List.of(new Beacon.BeaconPoint(0f, 0f, 20f)));
        return new Datagram(id, clock.nanos(), ByteBuffer.wrap(BeaconCodec.encode(b)));
    }

    @Test
    void theNewestBeaconOfEachSenderIsKept() {
        inbox.add(List.of(beacon(1, 0), beacon(3, 0), beacon(1, 1)));
        assertThat(inbox.receivedFor(clock.nanos())).containsOnlyKeys(1, 3);
        assertThat(inbox.receivedFor(clock.nanos()).get(1).beacon().sequence()).isEqualTo(1);
    }

    @Test
    void anOlderSequenceDoesNotReplaceANewerOne() {
        inbox.add(List.of(beacon(1, 7), beacon(1, 6)));
        assertThat(inbox.receivedFor(clock.nanos()).get(1).beacon().sequence()).isEqualTo(7);
    }

    @Test
    void beaconsExpireAfterT1FromTheirArrival() {
        inbox.add(List.of(beacon(1, 0)));
        clock.advance(Duration.ofSeconds(10));
        assertThat(inbox.receivedFor(clock.nanos())).containsOnlyKeys(1);
        assertThat(inbox.receivedFor(clock.nanos()).get(1).atNanos()).isZero();
        clock.advanceMillis(1);
        assertThat(inbox.receivedFor(clock.nanos())).isEmpty();
        // A sender that restarts its sequence after expiry is heard again.
        inbox.add(List.of(beacon(1, 0)));
        assertThat(inbox.receivedFor(clock.nanos())).containsOnlyKeys(1);
    }

    @Test
    void aDatagramThatIsNoBeaconIsCountedAndSkipped() {
        inbox.add(List.of(new Datagram(2, 0, ByteBuffer.wrap(new byte[] {1, 2, 3})), beacon(1, 0)));
        assertThat(inbox.malformed()).isEqualTo(1);
        assertThat(inbox.receivedFor(clock.nanos())).containsOnlyKeys(1);
    }
}
