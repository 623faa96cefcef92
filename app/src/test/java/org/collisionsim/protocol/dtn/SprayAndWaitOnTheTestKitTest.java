package org.collisionsim.protocol.dtn;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Binary spray and wait on the test kit's swarm: five drones together, the destination far away. */
class SprayAndWaitOnTheTestKitTest {

    @TempDir
    Path temp;

    private DtnSwarm swarm(int copies) throws Exception {
        return DtnSwarm.of(DtnSwarm.configure(new SprayAndWaitFactory(), temp,
                DtnSwarm.QUIET + "spray.copies = " + copies + "\n"), 200, temp, 0, 20, 40, 60, 80, 3000);
    }

    /** The copies of {@code m} the drones hold, summed, and how many drones hold one. */
    private static int[] copies(DtnSwarm s, Message m) {
        int copies = 0;
        int holders = 0;
        for (int id = 1; id <= 6; id++) {
            MessageStore.Copy c = s.node(id).store().copy(m.id().key());
            if (c != null) {
                copies += c.copies;
                holders++;
            }
        }
        return new int[] {copies, holders};
    }

    @Test
    void theNetworkNeverHoldsMoreThanLCopiesAndTheLastOnesWaitForTheDestination() throws Exception {
        for (int l : new int[] {1, 2, 4, 8}) {
            DtnSwarm s = swarm(l);
            Message m = s.create(1, 6);
            for (int step = 0; step < 200; step++) { // 20 s, looked at every tick
                s.advanceS(0.1);
                assertThat(copies(s, m)[0]).as("L = %d at step %d", l, step).isLessThanOrEqualTo(l);
            }
            int[] sprayed = copies(s, m);
            // five drones in range: L copies spread over min(L, 5) drones, one handover fewer than holders
            assertThat(sprayed[1]).as("holders, L = %d", l).isEqualTo(Math.min(l, 5));
            assertThat(sprayed[0]).as("copies, L = %d", l).isEqualTo(l);
            long handovers = 0;
            for (int id = 1; id <= 5; id++) {
                handovers += s.dataSent(id).size();
            }
            long crossed = 0; // two handovers to one drone at once: the copies add up there
            for (int id = 1; id <= 5; id++) {
                crossed += s.node(id).counts().duplicates;
            }
            assertThat(handovers).isBetween(sprayed[1] - 1L, l - 1 + crossed);
            assertThat(s.node(6).deliveries()).isEmpty();

            // waiting: nobody sends it on, however long they stay together
            s.advanceS(30);
            long later = 0;
            for (int id = 1; id <= 5; id++) {
                later += s.dataSent(id).size();
            }
            assertThat(later).isEqualTo(handovers);

            // the destination comes by: one holder hands it over, a direct delivery
            s.moveTo(6, 100);
            s.advanceS(5);
            assertThat(s.node(6).deliveries()).singleElement().satisfies(d -> assertThat(d.hops()).isBetween(1, 4));
            assertThat(copies(s, m)[0]).isLessThanOrEqualTo(l);
        }
    }

    @Test
    void eachHandoverGivesHalfTheCopies() {
        Router spray = Router.sprayAndWait(7);
        MessageStore.Copy c = new MessageStore.Copy(new Message(new MessageId(1, 1), 9, 0, 1, 0, 0), 7, 0);
        assertThat(spray.plan(c, 2)).isEqualTo(new Router.Handover(3, 4));
        c.copies = 1;
        assertThat(spray.plan(c, 2)).isNull();
        assertThat(spray.plan(c, 9)).as("to the destination, whatever is left").isEqualTo(new Router.Handover(1, 1));
        assertThat(spray.initialCopies()).isEqualTo(7);
    }
}
