package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicBoolean;
import org.collisionsim.clock.ClockMode;
import org.collisionsim.link.LinkModels;
import org.collisionsim.report.RunResult;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * On virtual time the same scenario, options and seed give the same results to the byte, whatever else the
 * machine is doing: one run alone, one beside a CPU hog on every core, on the 802.11a link (seeded losses).
 */
class VirtualTimeRepeatTest {

    private static final String[] FILES = {"summary.json", "summary.txt", "drone-1.csv", "drone-2.csv", "tracks.kml",
        "protocol-states.csv"};

    @TempDir
    Path temp;

    @Test
    void aProtocolRunRepeatsToTheByteUnderACpuHog() throws Exception {
        RunResult quiet = run("quiet");
        RunResult loaded;
        AtomicBoolean hogging = new AtomicBoolean(true);
        List<Thread> hogs = new ArrayList<>();
        for (int i = 0; i < Runtime.getRuntime().availableProcessors() * 2; i++) {
            Thread t = new Thread(() -> {
                long x = 0;
                while (hogging.get()) {
                    x += System.nanoTime() % 7; // busy: nothing to optimise away
                }
                assertThat(x).isNotNegative();
            }, "cpu-hog-" + i);
            t.setDaemon(true);
            t.start();
            hogs.add(t);
        }
        try {
            loaded = run("loaded");
        } finally {
            hogging.set(false);
        }
        for (Thread t : hogs) {
            t.join();
        }

        assertThat(quiet.outcome()).isEqualTo("completed");
        assertThat(quiet.drones()).allSatisfy(d -> assertThat(d.risksSolved()).isPositive());
        assertThat(loaded.outcome()).isEqualTo("completed");
        for (String f : FILES) {
            assertThat(temp.resolve("loaded").resolve(f)).as(f).hasSameBinaryContentAs(temp.resolve("quiet").resolve(f));
        }
        assertThat(Files.size(temp.resolve("quiet").resolve("drone-1.csv"))).isGreaterThan(10_000);
        // the states the replay colours by: both drones left normal flight to avoid each other, and came back
        assertThat(Files.readAllLines(temp.resolve("quiet").resolve("protocol-states.csv")))
                .first().isEqualTo("timeS,drone,state");
        assertThat(temp.resolve("quiet").resolve("protocol-states.csv")).content()
                .containsPattern("\\n[0-9.]+,1,NORMAL\\n")
                .containsPattern(",1,(STAND_STILL|MOVING_ASIDE|GO_ON_PLEASE)")
                .containsPattern(",2,(STAND_STILL|PASSING_BY)");
    }

    @Test
    void gpsNoiseVariesARunFromSeedToSeedAndRepeatsWithTheSameSeed() throws Exception {
        double a = run("noisy-1a", 1, 2.0).drones().get(0).flightTimeS();
        double again = run("noisy-1b", 1, 2.0).drones().get(0).flightTimeS();
        double b = run("noisy-2", 2, 2.0).drones().get(0).flightTimeS();

        assertThat(again).isEqualTo(a);
        assertThat(b).isNotEqualTo(a);
        assertThat(temp.resolve("noisy-1b").resolve("drone-1.csv"))
                .hasSameBinaryContentAs(temp.resolve("noisy-1a").resolve("drone-1.csv"));
        assertThat(Files.readString(temp.resolve("noisy-2").resolve("summary.json"))).contains("\"gpsNoiseM\" : \"2.0\"");
    }

    private RunResult run(String name) throws Exception {
        return run(name, Flights.SEED, 0);
    }

    private RunResult run(String name, long seed, double gpsNoiseM) throws Exception {
        RunSpec spec = Flights.spec(Flights.scenario("2-head-on"), temp, temp.resolve(name), true,
                Experiment.CollisionPolicy.STOP);
        ExperimentConfig c = spec.experiment();
        ExperimentConfig seeded = new ExperimentConfig(c.drones(), c.speedup(), c.minAltitudeM(), seed, c.bootTimeout(),
                c.takeOffTimeout(), c.stallTimeout(), c.testTimeout(), c.recordTracks(), c.startJitter(), c.wind(),
                ClockMode.VIRTUAL, c.mavlinkFaults(), gpsNoiseM);
        return new Runner().run(new RunSpec(spec.scenario(), spec.backend(),
                seeded, spec.sitlBinary(), spec.configDir(), spec.outDir(),
                spec.protocol(), spec.medium(), LinkModels.parse("80211a"), spec.collisions()), new Flights.Log());
    }
}
