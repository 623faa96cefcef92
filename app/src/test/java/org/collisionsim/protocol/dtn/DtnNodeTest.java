package org.collisionsim.protocol.dtn;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Predicate;
import org.collisionsim.api.Datagram;
import org.collisionsim.api.Parameters;
import org.junit.jupiter.api.Test;

/** Two nodes wired by hand, over an air that loses what the test says: the exchange recovers from losses. */
class DtnNodeTest {

    private static final long MS = 1_000_000L;

    /** Two nodes, 1 and 2, hearing each other but for the datagrams {@code lose} picks. */
    private static final class Pair {
        final List<List<Datagram>> inbox = List.of(new ArrayList<>(), new ArrayList<>());
        final DtnNode[] nodes = new DtnNode[2];
        final List<Wire.Frame> lost = new ArrayList<>();
        long now;

        Pair(Predicate<Wire.Frame> lose) {
            DtnSettings settings = DtnSettings.of(Parameters.defaults(DtnSettings.COMMON));
            for (int i = 0; i < 2; i++) {
                int self = i + 1;
                int other = 2 - i;
                nodes[i] = new DtnNode(self, settings, Router.EPIDEMIC, new DtnNode.Air() {
                    @Override
                    public boolean broadcast(ByteBuffer payload) {
                        return sendTo(other, payload);
                    }

                    @Override
                    public boolean sendTo(int droneId, ByteBuffer payload) {
                        Wire.Frame f = Wire.read(payload);
                        if (lose.test(f)) {
                            lost.add(f);
                        } else {
                            inbox.get(droneId - 1).add(new Datagram(self, now, payload));
                        }
                        return true;
                    }
                });
                nodes[i].start(0);
            }
        }

        /** Runs both for {@code ms}: hellos every second (drone 2 half a second later), ticks every 100 ms. */
        void run(long ms) {
            for (long end = now + ms * MS; now < end; now += 50 * MS) {
                for (int i = 0; i < 2; i++) {
                    if ((now + i * 500 * MS) % (1000 * MS) == 0) {
                        nodes[i].hello(now);
                    }
                    if (now % (100 * MS) == 0) {
                        List<Datagram> in = List.copyOf(inbox.get(i));
                        inbox.get(i).clear();
                        nodes[i].tick(now, in);
                    }
                }
            }
        }
    }

    /** A pair that loses the first datagram of {@code kind}. */
    private static Pair losingTheFirst(Class<? extends Wire.Frame> kind) {
        boolean[] once = {true};
        return new Pair(f -> {
            boolean lose = kind.isInstance(f) && once[0];
            once[0] &= !lose;
            return lose;
        });
    }

    @Test
    void aLostMessageIsSentAgainOnceTheNeighboursHelloShowsItMissing() {
        Pair p = losingTheFirst(Wire.Data.class);
        Message m = p.nodes[0].create(0, 2);
        Message other = p.nodes[0].create(0, 3);
        p.run(5000);
        assertThat(p.lost).hasSize(1);
        assertThat(p.nodes[1].deliveries()).extracting(Delivery::id).containsExactly(m.id());
        assertThat(p.nodes[1].store().holds(other.id().key())).isTrue();
        assertThat(p.nodes[0].counts().messagesSent).isEqualTo(3); // two, and the lost one again
        assertThat(p.nodes[1].counts().duplicates).isZero();
    }

    @Test
    void aLostPartOfTheSummaryVectorIsAskedForAgain() {
        Pair p = losingTheFirst(Wire.SummaryPart.class);
        Message m = p.nodes[0].create(0, 3);
        p.run(5000);
        assertThat(p.lost).hasSize(1);
        assertThat(p.nodes[1].store().holds(m.id().key())).isTrue();
        assertThat(p.nodes[0].counts().summaryRequestsSent).isEqualTo(2);
    }

    @Test
    void inSteadyContactTheHellosAloneKeepTheNeighboursInStep() {
        Pair p = new Pair(f -> false);
        p.nodes[0].create(0, 3);
        p.run(3000);
        long requests = p.nodes[0].counts().summaryRequestsSent + p.nodes[1].counts().summaryRequestsSent;
        long bytes = p.nodes[0].counts().bytesSent + p.nodes[1].counts().bytesSent;
        p.run(60_000);
        assertThat(p.nodes[0].counts().summaryRequestsSent + p.nodes[1].counts().summaryRequestsSent)
                .isEqualTo(requests);
        // a minute of contact with nothing new: two 13-byte hellos a second, nothing else
        assertThat(p.nodes[0].counts().bytesSent + p.nodes[1].counts().bytesSent - bytes)
                .isEqualTo(2 * 60 * Wire.HELLO_BYTES);
        // and a new message is sent at once: its maker's model of the other is still good, nothing is asked
        long makersRequests = p.nodes[1].counts().summaryRequestsSent;
        p.nodes[1].create(p.now, 3);
        p.run(300);
        assertThat(p.nodes[0].store().size()).isEqualTo(2);
        assertThat(p.nodes[1].counts().summaryRequestsSent).isEqualTo(makersRequests);
    }
}
