package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.collisionsim.link.LinkModels;
import org.collisionsim.link.Ns3Program;
import org.collisionsim.report.RunResult;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/** The thesis' head-on encounter flown over a shared channel, the in-JVM carrier-sense one and ns-3. */
@ResourceLock(Flights.ONE_FLIGHT_AT_A_TIME)
class SharedChannelFlightTest {

    /** The lock of the tests that start ns-3 processes in this JVM (Ns3ProcessTest says why). */
    private static final String NS3_CHILDREN = "collisionsim-ns3-children";

    private static final String[] FILES = {"summary.json", "summary.txt", "drone-1.csv", "drone-2.csv",
        "protocol-states.csv"};

    @TempDir
    Path temp;

    @Test
    void overTheCarrierSenseChannelTheDronesAvoidEachOther() throws Exception {
        RunResult r = run("csma", "csma");
        assertThat(r.outcome()).isEqualTo("completed");
        assertThat(r.collisions()).isEmpty();
        assertThat(r.beacons().delivered()).isPositive();
        assertThat(r.beacons().channel().perDrone()).hasSize(2)
                .allSatisfy(c -> assertThat(c.received()).isPositive());
        // the drones start 1.4 km apart and pass within 10 m: delivery falls with the distance
        assertThat(r.beacons().channel().byDistance().get(0).ratio())
                .isGreaterThan(r.beacons().channel().byDistance().get(20).ratio());
        assertThat(temp.resolve("csma").resolve("summary.txt")).content().contains("Channel: ", "Delivery by distance:");
        assertThat(temp.resolve("csma").resolve("plots").resolve("delivery.png")).isNotEmptyFile();
    }

    /**
     * Paced to the wall clock (as the desktop and SITL runs are), the channel advances with the run's simulated
     * time: the run is its virtual twin, however busy the machine, but for how the host kept up.
     */
    @Test
    void overTheCarrierSenseChannelAPacedRunIsItsVirtualTwin() throws Exception {
        run("csma", "virtual");
        RunResult paced = new Runner().run(Flights.scaled(spec("csma", "paced")), new Flights.Log());
        assertThat(paced.pacing()).isNotNull();
        assertThat(paced.beacons().channel().shared()).isTrue();
        for (String f : FILES) {
            assertThat(withoutPacing(temp.resolve("paced").resolve(f))).as(f)
                    .isEqualTo(withoutPacing(temp.resolve("virtual").resolve(f)));
        }
    }

    /**
     * A results file without how the run was paced: the clock, the speed-up and how the host kept up (summary.json's
     * fields and configuration entries, summary.txt's lines).
     */
    private static String withoutPacing(Path file) throws IOException {
        String text = Files.readString(file);
        return text.replaceAll("(?s),\\s*\"pacing\" : \\{[^}]*\\}", "")
                .replaceAll("(?m)^.*\\b(speedup|clock|pacing)\\b.*\\R", "");
    }

    @Tag("ns3")
    @ResourceLock(NS3_CHILDREN)
    @Test
    void overNs3TheRunRepeatsToTheByte() throws Exception {
        Assumptions.assumeTrue(Ns3Program.installed(), "ns-3 is not installed (" + Ns3Program.PACKAGES + ")");
        RunResult first = run("ns3", "ns3-a");
        run("ns3", "ns3-b");
        assertThat(first.outcome()).isEqualTo("completed");
        assertThat(first.collisions()).isEmpty();
        assertThat(first.beacons().channel().perDrone()).hasSize(2)
                .allSatisfy(c -> assertThat(c.received()).isPositive());
        assertThat(first.configuration()).containsEntry("link", "ns3").containsEntry("link.loss", "logdistance")
                .containsEntry("link.txGainDbi", "5");
        for (String f : FILES) {
            assertThat(temp.resolve("ns3-b").resolve(f)).as(f).hasSameBinaryContentAs(temp.resolve("ns3-a").resolve(f));
        }
    }

    private RunResult run(String link, String name) throws Exception {
        return new Runner().run(spec(link, name), new Flights.Log());
    }

    private RunSpec spec(String link, String name) throws Exception {
        RunSpec spec = Flights.spec(Flights.scenario("2-head-on"), temp, temp.resolve(name), true,
                Experiment.CollisionPolicy.STOP);
        return new RunSpec(spec.scenario(), spec.backend(), spec.experiment(), spec.sitlBinary(),
                spec.configDir(), spec.outDir(), spec.protocol(), spec.medium(), LinkModels.parse(link),
                spec.collisions());
    }
}
