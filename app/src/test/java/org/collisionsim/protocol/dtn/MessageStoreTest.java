package org.collisionsim.protocol.dtn;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** The buffer: its drop policies, TTL expiry, the summary vector's digest, the occupancy it reports. */
class MessageStoreTest {

    private static final long S = 1_000_000_000L;

    /** Message {@code seq} of drone 1 for drone 9, made at {@code createdS}, living 100 s. */
    private static Message message(int seq, long createdS) {
        return new Message(new MessageId(1, seq), 9, createdS * S, 100 * S, 10, 0);
    }

    private static List<Integer> held(MessageStore store) {
        return store.copies().stream().map(c -> c.message.id().seq()).toList();
    }

    /** OLDEST drops the message made first (1), FIFO the one taken first (2), whenever it was made. */
    @ParameterizedTest
    @CsvSource({"OLDEST, 1, 2", "FIFO, 2, 1"})
    void aFullBufferDropsThePolicysVictim(DropPolicy policy, int dropped, int kept) {
        MessageStore store = new MessageStore(2, policy);
        store.add(message(2, 20), 0, 20 * S);
        store.add(message(1, 10), 0, 21 * S); // made earlier, taken later
        MessageStore.Added a = store.add(message(3, 30), 0, 30 * S);
        assertThat(a.stored()).isTrue();
        assertThat(a.dropped().message.id().seq()).isEqualTo(dropped);
        assertThat(held(store)).containsExactlyInAnyOrder(kept, 3);
    }

    @Test
    void aFullBufferRefusesTheNewcomerUnderTail() {
        MessageStore store = new MessageStore(2, DropPolicy.TAIL);
        store.add(message(1, 10), 0, 10 * S);
        store.add(message(2, 20), 0, 20 * S);
        MessageStore.Added a = store.add(message(3, 30), 0, 30 * S);
        assertThat(a.stored()).isFalse();
        assertThat(a.dropped()).isNull();
        assertThat(held(store)).containsExactly(1, 2);
    }

    @Test
    void messagesAndDeliveredIdsGoWhenTheyExpire() {
        MessageStore store = new MessageStore(10, DropPolicy.OLDEST);
        store.add(message(1, 0), 0, 0);
        store.add(message(2, 50), 0, 50 * S);
        store.markDelivered(new MessageId(2, 1).key(), 120 * S);
        assertThat(store.expire(99 * S)).isEmpty();
        assertThat(store.expire(100 * S)).extracting(c -> c.message.id().seq()).containsExactly(1);
        assertThat(store.summarySize()).isEqualTo(2);
        assertThat(store.expire(120 * S)).isEmpty();
        assertThat(store.knowsDelivered(new MessageId(2, 1).key())).isFalse();
        assertThat(store.expire(150 * S)).hasSize(1);
        assertThat(store.summarySize()).isZero();
        assertThat(store.digest()).as("an empty vector's digest").isZero();
    }

    @Test
    void theDigestDependsOnWhatIsHeldNotOnTheOrderNorOnTheWay() {
        MessageStore a = new MessageStore(10, DropPolicy.OLDEST);
        MessageStore b = new MessageStore(10, DropPolicy.OLDEST);
        a.add(message(1, 0), 0, 0);
        a.add(message(2, 0), 0, 0);
        a.add(message(3, 0), 0, 0);
        a.remove(new MessageId(1, 3).key());
        b.add(message(2, 0), 0, 0);
        b.add(message(1, 0), 0, 0);
        assertThat(a.digest()).isEqualTo(b.digest());
        long held = a.digest();
        a.markDelivered(new MessageId(1, 7).key(), S);
        assertThat(a.digest()).isNotEqualTo(held);
        long fromEntries = 0;
        for (long e : a.summary()) {
            fromEntries ^= MessageStore.mix(e);
        }
        assertThat(a.digest()).isEqualTo(fromEntries);
        // held and delivered are told apart
        assertThat(MessageStore.mix(MessageStore.entry(5, true))).isNotEqualTo(MessageStore.mix(MessageStore.entry(5, false)));
    }

    @Test
    void theOccupancyIsATimeWeightedMeanAndAMaximum() {
        MessageStore store = new MessageStore(10, DropPolicy.OLDEST);
        store.observeFrom(0);
        store.add(message(1, 0), 0, 0); // 1 message for 10 s
        store.add(message(2, 10), 0, 10 * S); // 2 for 10 s
        store.observe(20 * S);
        store.remove(new MessageId(1, 1).key());
        store.remove(new MessageId(1, 2).key()); // then none for 20 s
        store.observe(40 * S);
        assertThat(store.meanOccupancy(0)).isEqualTo((10 + 20) / 40.0);
        assertThat(store.maxOccupancy()).isEqualTo(2);
        assertThat(store.carryingNanos()).isEqualTo(20 * S);
    }
}
