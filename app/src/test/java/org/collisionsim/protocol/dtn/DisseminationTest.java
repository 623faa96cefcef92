package org.collisionsim.protocol.dtn;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.ByteBuffer;
import org.junit.jupiter.api.Test;

/** Store-and-forward between three drones by hand: 1 the source, 2 meets 1, then 3 meets only 2. */
class DisseminationTest {

    private final Dissemination one = new Dissemination(1, 1, 100);
    private final Dissemination two = new Dissemination(2, 1, 100);
    private final Dissemination three = new Dissemination(3, 1, 100);

    /** Delivers every datagram of {@code from}'s turn to {@code to} at {@code atNanos}. */
    private static boolean hear(Dissemination from, int fromId, Dissemination to, long atNanos) {
        boolean got = false;
        for (ByteBuffer b : from.turn()) {
            got |= to.receive(fromId, atNanos, b);
        }
        return got;
    }

    @Test
    void theMessageIsCarriedToADroneTheSourceNeverMeets() {
        one.testStarted(1_000_000_000L);
        two.testStarted(1_000_000_000L);
        three.testStarted(1_000_000_000L);
        assertThat(one.holds()).isTrue();
        assertThat(two.holds()).isFalse();

        // The source sends the message only once it heard a drone without it.
        assertThat(hear(one, 1, two, 2_000_000_000L)).isFalse();
        hear(two, 2, one, 2_000_000_000L);
        assertThat(hear(one, 1, two, 3_000_000_000L)).isTrue();
        assertThat(two.delayS()).contains(2.0);
        assertThat(two.hops()).isEqualTo(1);
        assertThat(two.fromId()).isEqualTo(1);

        hear(three, 3, two, 10_000_000_000L);
        assertThat(hear(two, 2, three, 11_000_000_000L)).isTrue();
        assertThat(three.delayS()).contains(10.0);
        assertThat(three.hops()).isEqualTo(2);
        assertThat(three.fromId()).isEqualTo(2);

        // Nobody lacks it now: holders only say hello; a copy that still arrives is counted, not taken.
        assertThat(two.turn()).hasSize(1);
        hear(one, 1, two, 12_000_000_000L);
        assertThat(two.turn()).hasSize(1);
    }

    @Test
    void aCopyOfAMessageAlreadyHeldIsCountedAndBytesThatAreNoMessageAreIgnored() {
        one.testStarted(0);
        hear(two, 2, one, 1);
        ByteBuffer[] sent = one.turn();
        assertThat(two.receive(1, 2, sent[1].duplicate())).isTrue();
        assertThat(two.receive(1, 3, sent[1].duplicate())).isFalse();
        assertThat(two.copiesHeard()).isEqualTo(1);
        assertThat(three.receive(1, 4, ByteBuffer.wrap(new byte[] {'M'}))).isFalse();
        assertThat(three.receive(1, 4, ByteBuffer.wrap(new byte[] {'X', 1, 2}))).isFalse();
        assertThat(three.holds()).isFalse();
        assertThat(sent[1].remaining()).isEqualTo(Dissemination.MESSAGE_HEADER_BYTES + 100);
    }
}
