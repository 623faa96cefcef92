package org.collisionsim.protocol.dtn;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.DroneStats;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Epidemic routing on the test kit's swarm: drones within 200 m hear each other, the test moves them. */
class EpidemicOnTheTestKitTest {

    private static final double RANGE_M = 200;

    @TempDir
    Path temp;

    private DtnSwarm swarm(String properties, double... eastM) throws Exception {
        return DtnSwarm.of(DtnSwarm.configure(new EpidemicFactory(), temp, DtnSwarm.QUIET + properties), RANGE_M, temp,
                eastM);
    }

    @Test
    void theSummaryVectorsExchangeSendsOnlyTheMessagesTheOtherLacks() throws Exception {
        DtnSwarm s = swarm("", 0, 50, 5000); // drone 3, the destination, far away
        Message a = s.create(1, 3);
        s.advanceS(3);
        assertThat(s.node(2).store().holds(a.id().key())).isTrue();
        assertThat(s.dataSent(1)).extracting(d -> d.message().id()).containsExactly(a.id());

        s.moveTo(2, 1000); // out of range: drone 1 makes two more once it no longer hears drone 2
        s.advanceS(3);
        Message b = s.create(1, 3);
        Message c = s.create(1, 3);
        s.advanceS(5);
        assertThat(s.dataSent(1)).hasSize(1);
        s.moveTo(2, 50);
        s.advanceS(5);

        // drone 1 sent b and c once each, not a again; drone 2, who had nothing new, sent nothing
        assertThat(s.dataSent(1)).extracting(d -> d.message().id()).containsExactly(a.id(), b.id(), c.id());
        assertThat(s.dataSent(2)).isEmpty();
        assertThat(s.node(2).store().copies()).extracting(x -> x.message.id()).containsExactly(a.id(), b.id(), c.id());
        assertThat(s.node(2).store().digest()).isEqualTo(s.node(1).store().digest());
    }

    @Test
    void aMessageReachesADestinationOutOfTheSourcesRangeThroughARelayThatCarriesIt() throws Exception {
        DtnSwarm s = swarm("", 0, 100, 2000);
        s.advanceS(2);
        Message m = s.create(1, 3);
        s.advanceS(3);
        assertThat(s.node(2).store().holds(m.id().key())).isTrue();
        assertThat(s.node(3).deliveries()).isEmpty();

        s.moveTo(2, 1900); // carried 1.8 km, out of drone 1's range, into drone 3's
        s.advanceS(10);
        assertThat(s.node(3).deliveries()).singleElement().satisfies(d -> {
            assertThat(d.id()).isEqualTo(m.id());
            assertThat(d.hops()).isEqualTo(2);
            assertThat(d.fromId()).isEqualTo(2);
            assertThat(d.latencyS()).isBetween(3.0, 5.0);
        });

        Map<Integer, DroneStats> stats = s.swarm.finishTest();
        assertThat(stats.get(1).counters()).containsEntry("created", 1L).containsEntry("delivered", 0L)
                .containsEntry("messagesSent", 1L);
        assertThat(stats.get(2).counters()).containsEntry("relayed", 1L);
        assertThat(stats.get(3).counters()).containsEntry("delivered", 1L).containsEntry("relayed", 1L)
                .containsEntry("duplicates", 0L);
        assertThat(stats.get(3).measures().get("latencyMeanS")).isBetween(3.0, 5.0);
        assertThat(stats.get(3).measures().get("hopsMean")).isEqualTo(2.0);
        assertThat(stats.get(2).measures().get("bufferMeanMessages")).isBetween(0.5, 1.0);
        String csv = Files.readString(temp.resolve("protocol-files/drone-3/" + DtnDrone.DELIVERIES_CSV));
        assertThat(csv.lines().toList()).hasSize(2).first()
                .isEqualTo("message,source,destination,createdS,deliveredS,latencyS,hops,from");
        assertThat(csv.lines().toList().get(1)).startsWith("1-1,1,3,2.000,").endsWith(",2,2");
        assertThat(Files.readString(temp.resolve("protocol-files/drone-1/" + DtnDrone.CREATED_CSV)))
                .isEqualTo("message,source,destination,createdS,ttlS,bytes\n1-1,1,3,2.000,300.000,1000\n");
    }

    @Test
    void aMessageExpiresEverywhereAtItsTtlAndIsNeverDeliveredAfter() throws Exception {
        DtnSwarm s = swarm("dtn.ttlS = 5\n", 0, 100, 2000);
        Message m = s.create(1, 3);
        s.advanceS(3);
        assertThat(s.node(2).store().holds(m.id().key())).isTrue();
        s.advanceS(3);
        assertThat(s.node(1).store().isEmpty()).isTrue();
        assertThat(s.node(2).store().isEmpty()).isTrue();
        s.moveTo(3, 150);
        s.advanceS(5);
        assertThat(s.node(3).deliveries()).isEmpty();
        Map<Integer, DroneStats> stats = s.swarm.finishTest();
        assertThat(stats.get(1).counters()).containsEntry("droppedTtl", 1L);
        assertThat(stats.get(2).counters()).containsEntry("droppedTtl", 1L);
        assertThat(stats.get(3).counters()).containsEntry("delivered", 0L).containsEntry("relayed", 0L);
    }

    @Test
    void aFullBufferDropsTheOldestMessageAndOnlyTheRestTravel() throws Exception {
        DtnSwarm s = swarm("dtn.bufferMessages = 2\n", 0, 1000, 5000);
        Message first = s.create(1, 3);
        s.advanceS(1);
        Message second = s.create(1, 3);
        Message third = s.create(1, 3);
        s.moveTo(2, 50);
        s.advanceS(4);
        assertThat(s.node(1).store().copies()).extracting(c -> c.message.id()).containsExactly(second.id(), third.id());
        assertThat(s.node(2).store().copies()).extracting(c -> c.message.id()).containsExactly(second.id(), third.id());
        assertThat(s.node(1).counts().droppedBuffer).isEqualTo(1);
        assertThat(s.dataSent(1)).extracting(d -> d.message().id()).doesNotContain(first.id());
    }

    @Test
    void aFullBufferUnderTailKeepsWhatItHoldsAndRefusesTheNewcomer() throws Exception {
        DtnSwarm s = swarm("dtn.bufferMessages = 2\ndtn.dropPolicy = tail\n", 0, 1000, 5000);
        Message first = s.create(1, 3);
        Message second = s.create(1, 3);
        s.create(1, 3);
        assertThat(s.node(1).store().copies()).extracting(c -> c.message.id()).containsExactly(first.id(), second.id());
        assertThat(s.node(1).counts().droppedBuffer).isEqualTo(1);
        assertThat(s.node(1).counts().created).isEqualTo(3);
    }

    @Test
    void withImmunityTheNewsOfADeliveryClearsTheRelaysBuffers() throws Exception {
        for (boolean immunity : new boolean[] {false, true}) {
            DtnSwarm s = swarm("dtn.immunity = " + immunity + "\n", 0, 100, 2000);
            Message m = s.create(1, 3);
            s.advanceS(3);
            s.moveTo(3, 150); // in range of both
            s.advanceS(5);
            assertThat(s.node(3).deliveries()).hasSize(1);
            s.advanceS(5);
            for (int relay : List.of(1, 2)) {
                assertThat(s.node(relay).store().holds(m.id().key())).as("immunity %s, drone %d", immunity, relay)
                        .isEqualTo(!immunity);
                assertThat(s.node(relay).counts().droppedImmunity).isEqualTo(immunity ? 1 : 0);
            }
            // either way, nobody sends it to its destination again
            long toTheDestination = s.dataSent(1).size() + s.dataSent(2).size();
            s.advanceS(10);
            assertThat(s.dataSent(1).size() + s.dataSent(2).size()).isEqualTo(toTheDestination);
        }
    }

    @Test
    void theGeneratorWritesToRandomOtherDronesAtTheMeanRate() throws Exception {
        DtnSwarm s = DtnSwarm.of(DtnSwarm.configure(new EpidemicFactory(), temp, "dtn.messageIntervalS = 2\n"),
                RANGE_M, temp, 0, 50, 100, 150);
        s.advanceS(400);
        long created = 0;
        for (int id = 1; id <= 4; id++) {
            List<Message> mine = s.node(id).created();
            created += mine.size();
            int self = id;
            assertThat(mine).allSatisfy(m -> assertThat(m.destination()).isBetween(1, 4).isNotEqualTo(self));
            assertThat(mine.stream().map(Message::destination).distinct()).hasSize(3);
        }
        assertThat(created / 4.0).isCloseTo(200, within(40.0)); // 400 s at one per 2 s, Poisson
        // all within range, and the TTL longer than the test: every message made a second ago has arrived
        long delivered = 0;
        for (int id = 1; id <= 4; id++) {
            delivered += s.node(id).deliveries().size();
        }
        assertThat(delivered).isGreaterThanOrEqualTo(created - 4);
    }
}
