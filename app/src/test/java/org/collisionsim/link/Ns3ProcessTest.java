package org.collisionsim.link;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.collisionsim.api.InputException;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/** The real ns-3 program, built from ns3/ if need be; skipped where ns-3 is not installed. */
@Tag("ns3")
@ResourceLock(Ns3ProcessTest.NS3_CHILDREN)
class Ns3ProcessTest {

    /**
     * Held by the tests that start ns-3 processes in this JVM, so that those counting them see only their own
     * (Ns3ProgramTest holds it too, and the same name stands in ChannelCarrierTest and SharedChannelFlightTest).
     */
    static final String NS3_CHILDREN = "collisionsim-ns3-children";

    private static final long MS = 1_000_000;
    private static final int FRAMES = 50;

    private static Ns3Link defaults;

    @BeforeAll
    static void ns3() throws InputException {
        Assumptions.assumeTrue(Ns3Program.installed(), "ns-3 is not installed (" + Ns3Program.PACKAGES + ")");
        defaults = (Ns3Link) LinkModels.parse("ns3");
    }

    @Test
    void twoNodesAt50mHearEachOtherAndAt150mDoNot() throws IOException {
        List<Reception> near = beacons(defaults, 50, 1);
        assertThat(near).hasSize(FRAMES);
        assertThat(near.get(0).receiver()).isEqualTo(1);
        assertThat(near.get(0).powerDbm()).isBetween(-73.0, -70.0); // 16 dBm + 2 × 5 dBi − 97.6 dB
        assertThat(near.get(0).atNanos()).isGreaterThan(20 * MS);
        assertThat(beacons(defaults, 150, 1)).isEmpty(); // −82 dBm, where frames are no longer detected, at 111 m
    }

    @Test
    void withNs3sOwn0dBiAntennasTheRangeEndsNear50m(@TempDir Path tmp) throws Exception {
        Path file = Files.writeString(tmp.resolve("ns3.properties"), "txGainDbi = 0\nrxGainDbi = 0\n");
        Ns3Link bare = (Ns3Link) LinkModels.parse("ns3:" + file);
        assertThat(beacons(bare, 50, 1)).hasSize(FRAMES);
        assertThat(beacons(bare, 75, 1)).isEmpty(); // −82 dBm at 51.5 m
    }

    @Test
    void theSpectrumPhyHearsAt50mToo() throws IOException {
        Ns3Link spectrum = new Ns3Link(null, with("phy", "spectrum"), defaults.binary());
        assertThat(beacons(spectrum, 50, 1)).hasSize(FRAMES);
        assertThat(beacons(spectrum, 300, 1)).isEmpty();
    }

    @Test
    void theSameCommandsGiveTheSameAnswers() throws IOException {
        Ns3Link fading = new Ns3Link(null, with("loss", "nakagami"), defaults.binary());
        String first = beacons(fading, 120, 7).toString();
        assertThat(beacons(fading, 120, 7).toString()).isEqualTo(first);
        assertThat(beacons(fading, 120, 8).toString()).isNotEqualTo(first);
    }

    @Test
    void theProcessIsGoneAfterClose() throws IOException {
        Channel ch = defaults.open(2, 1);
        List<ProcessHandle> running = ProcessHandle.current().children()
                .filter(p -> p.info().command().orElse("").endsWith("radio-lockstep")).toList();
        assertThat(running).hasSize(1);
        ch.close();
        assertThat(running.get(0).isAlive()).isFalse();
    }

    @Test
    void aBadSettingIsRefusedInOneLineNamingTheFile(@TempDir Path tmp) throws IOException {
        Path file = Files.writeString(tmp.resolve("ns3.properties"), "loss = cosmic\n");
        assertThatThrownBy(() -> LinkModels.parse("ns3:" + file))
                .isInstanceOf(InputException.class)
                .hasMessageStartingWith(file.toString())
                .hasMessageContaining("loss: expected logdistance")
                .satisfies(e -> assertThat(e.getMessage()).doesNotContain("\n"));
    }

    @Test
    void countersSplitTheLosses() throws IOException {
        try (Channel ch = defaults.open(3, 1)) {
            ch.place(0, 0, 0, 10);
            ch.place(1, 30, 0, 10);
            ch.place(2, 500, 0, 10);
            ch.advance(MS);
            ch.transmit(0, 1, 100);
            ch.transmit(1, 2, 100); // at the same instant: both defer the same DIFS and collide at each other
            ch.advance(100 * MS);
            var c = ch.counters();
            assertThat(c.get(0).sent()).isEqualTo(1);
            assertThat(c.get(2).lostByPropagation()).isEqualTo(2);
            assertThat(c.get(0).received() + c.get(0).lostByCollision() + c.get(0).lostByPropagation()).isEqualTo(1);
        }
    }

    /** The default settings but one. */
    private static Map<String, String> with(String key, String value) {
        Map<String, String> s = new LinkedHashMap<>(defaults.settings());
        s.put(key, value);
        return s;
    }

    /** Node 0 broadcasts {@link #FRAMES} frames of 100 bytes every 20 ms to node 1 {@code distanceM} away. */
    private static List<Reception> beacons(Ns3Link link, double distanceM, long seed) throws IOException {
        List<Reception> got = new ArrayList<>();
        try (Channel ch = link.open(2, seed)) {
            ch.place(0, 700_000, 4_400_000, 10);
            ch.place(1, 700_000 + distanceM, 4_400_000, 10);
            for (int i = 1; i <= FRAMES; i++) {
                got.addAll(ch.advance(i * 20 * MS));
                ch.transmit(0, i, 100);
            }
            got.addAll(ch.advance((FRAMES + 5) * 20 * MS));
        }
        return got;
    }
}
