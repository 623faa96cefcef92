package org.collisionsim.protocol.dtn;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.DroneStats;
import org.collisionsim.api.InputException;
import org.collisionsim.api.Parameter;
import org.collisionsim.api.Protocol;
import org.collisionsim.api.ProtocolFactory;
import org.collisionsim.experiment.ProtocolCatalog;
import org.collisionsim.testkit.FakeDrone;
import org.collisionsim.testkit.Swarm;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The three plug-ins as the engine finds them, their parameters, and a run that repeats with its seed. */
class DtnPluginTest {

    @TempDir
    Path temp;

    @Test
    void theEngineFindsTheThreeWithDefaultsAFileCouldHold() throws Exception {
        ProtocolCatalog catalog = ProtocolCatalog.builtIn();
        for (String name : List.of("dtn", "epidemic", "spray-and-wait")) {
            ProtocolFactory f = catalog.find(name);
            assertThat(f.name()).isEqualTo(name);
            for (Parameter p : f.parameters()) {
                assertThat(p.problem(p.defaultValue())).as(name + " " + p.key()).isNull();
            }
            Protocol protocol = f.configure(null);
            assertThat(protocol.avoidsCollisions()).isFalse();
            assertThat(protocol.parameters()).containsEntry("dtn.helloPeriodMs", "1000")
                    .containsEntry("dtn.bufferMessages", "100");
        }
        assertThat(catalog.find("epidemic").parameters()).extracting(Parameter::key)
                .doesNotContain("spray.copies", "dtn.router");
        assertThat(catalog.find("spray-and-wait").parameters()).extracting(Parameter::key).contains("spray.copies");
    }

    @Test
    void dtnPicksItsRouterFromItsFile() throws Exception {
        Path file = temp.resolve("dtn.properties");
        Files.writeString(file, "dtn.router = spray-and-wait\nspray.copies = 6\n");
        assertThat(new DtnFactory().router(org.collisionsim.api.Parameters.load(file, new DtnFactory().parameters()))
                .initialCopies()).isEqualTo(6);
        assertThat(new DtnFactory().router(org.collisionsim.api.Parameters.defaults(new DtnFactory().parameters())))
                .isSameAs(Router.EPIDEMIC);
        Files.writeString(file, "dtn.dropPolicy = random\n");
        assertThatThrownBy(() -> new EpidemicFactory().configure(file)).isInstanceOf(InputException.class)
                .hasMessageContaining("dtn.dropPolicy: must be one of oldest, fifo, tail, got random");
        Files.writeString(file, "dtn.messageBytes = 1445\n");
        assertThatThrownBy(() -> new EpidemicFactory().configure(file)).isInstanceOf(InputException.class)
                .hasMessageContaining("must be [0, 1444]");
    }

    /** Five drones on circles of their own, making messages at random, seeded as the engine seeds them. */
    private Map<Integer, DroneStats> fly(ProtocolFactory factory, long seed) throws Exception {
        Protocol p = DtnSwarm.configure(factory, temp, "dtn.messageIntervalS = 3\ndtn.ttlS = 60\n");
        List<org.collisionsim.api.GeoPoint> at = new ArrayList<>();
        for (int i = 0; i < 5; i++) {
            at.add(DtnSwarm.point(i * 300));
        }
        Swarm s = new Swarm(p, at, 150);
        for (int id = 1; id <= 5; id++) {
            s.drone(id).seedRandom(seed * 1000 + id);
            s.drone(id).setResultsDir(temp.resolve("seed-" + seed));
        }
        s.start();
        s.startTest();
        for (int step = 1; step <= 1800; step++) { // 180 s; drone i circles its start at 10 m/s, radius 200 m
            s.advance(Duration.ofMillis(100));
            for (int id = 1; id <= 5; id++) {
                double angle = step * 0.1 * 10 / 200.0 * (id % 2 == 0 ? 1 : -1) + id;
                s.drone(id).placeAt(FakeDrone.offset(DtnSwarm.HOME, (id - 1) * 300 + 200 * Math.cos(angle),
                        200 * Math.sin(angle), 10), 10, 0, "AUTO");
            }
        }
        return s.finishTest();
    }

    @Test
    void aRunRepeatsToTheCountWithItsSeedAndAnotherSeedDrawsAnother() throws Exception {
        for (ProtocolFactory f : List.of(new EpidemicFactory(), new SprayAndWaitFactory())) {
            Map<Integer, DroneStats> once = fly(f, 1);
            Map<Integer, DroneStats> again = fly(f, 1);
            Map<Integer, DroneStats> other = fly(f, 2);
            assertThat(again).as(f.name()).isEqualTo(once);
            assertThat(other).as(f.name()).isNotEqualTo(once);
            long delivered = once.values().stream().mapToLong(d -> d.counters().get("delivered")).sum();
            long created = once.values().stream().mapToLong(d -> d.counters().get("created")).sum();
            assertThat(created).as(f.name()).isBetween(200L, 400L);
            assertThat(delivered).as(f.name()).isPositive().isLessThan(created);
        }
    }
}
