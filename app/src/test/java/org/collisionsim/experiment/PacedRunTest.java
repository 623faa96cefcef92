package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.collisionsim.CpuHogs;
import org.collisionsim.clock.ClockMode;
import org.collisionsim.link.LinkModels;
import org.collisionsim.report.RunResult;
import org.collisionsim.report.TrackSample;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * One engine: a run paced to the wall clock is the virtual run, only slower. 2-head-on with the thesis protocol on
 * the 802.11a link (seeded losses), on virtual time, then paced at 20× and at 50×, the last beside two busy-looping
 * processes pinned to the JVM's cores: every results file is the same to the byte, but for the lines that describe
 * the pace.
 */
@ResourceLock(Flights.ONE_FLIGHT_AT_A_TIME)
class PacedRunTest {

    private static final String[] SAME_BYTES = {"drone-1.csv", "drone-2.csv", "tracks.kml", "protocol-states.csv"};

    @TempDir
    Path temp;

    @Test
    void aPacedRunGivesTheVirtualRunsResultsEvenBesideTwoCpuHogs() throws Exception {
        RunResult virtual = run("virtual", ClockMode.VIRTUAL, 1);
        RunResult at20 = run("paced-20", ClockMode.SCALED, 20);
        RunResult at50;
        try (CpuHogs hogs = new CpuHogs(2)) {
            at50 = run("paced-50", ClockMode.SCALED, 50);
        }

        for (RunResult r : List.of(virtual, at20, at50)) {
            r.drones().forEach(d -> assertNoCollapse(d.id(), d.track()));
        }
        assertThat(virtual.outcome()).isEqualTo("completed");
        assertThat(virtual.drones()).allSatisfy(d -> assertThat(d.risksSolved()).isPositive());
        assertThat(at20.pacing().requestedSpeedup()).isEqualTo(20);
        assertThat(at50.pacing().requestedSpeedup()).isEqualTo(50);
        for (String run : List.of("paced-20", "paced-50")) {
            for (String f : SAME_BYTES) {
                assertThat(temp.resolve(run).resolve(f)).as(run + "/" + f)
                        .hasSameBinaryContentAs(temp.resolve("virtual").resolve(f));
            }
            assertThat(withoutPace(temp.resolve(run).resolve("summary.json"))).as(run + "/summary.json")
                    .isEqualTo(withoutPace(temp.resolve("virtual").resolve("summary.json")));
            assertThat(withoutPace(temp.resolve(run).resolve("summary.txt"))).as(run + "/summary.txt")
                    .isEqualTo(withoutPace(temp.resolve("virtual").resolve("summary.txt")));
        }
    }

    private RunResult run(String name, ClockMode clock, double speedup) throws Exception {
        RunSpec spec = Flights.spec(Flights.scenario("2-head-on"), temp, temp.resolve(name), true,
                Experiment.CollisionPolicy.STOP);
        RunSpec paced = new RunSpec(spec.scenario(), spec.backend(), ExperimentConfig.defaults(
                spec.experiment().drones(), speedup, 5, Flights.SEED).withClock(clock), null, spec.configDir(),
                spec.outDir(), spec.protocol(), spec.medium(), LinkModels.parse("80211a"), spec.collisions());
        Flights.Log log = new Flights.Log();
        RunResult r = new Runner().run(paced, log);
        assertThat(r.warnings()).as(log::toString).isEmpty();
        return r;
    }

    /**
     * The invariant behind the altitude collapse seen on the old wall-clock engine (drones at 0 m in GUIDED and
     * LOITER, an RC override that lapsed while its thread starved): once up, a drone in LOITER or GUIDED never
     * reports 0.5 m or less, and in AUTO only in its final landing.
     */
    static void assertNoCollapse(int id, List<TrackSample> track) {
        int up = 0;
        while (up < track.size() && track.get(up).relativeAltM() < 4) {
            up++;
        }
        for (int i = up; i < track.size(); i++) {
            TrackSample t = track.get(i);
            if (t.relativeAltM() > 0.5) {
                continue;
            }
            assertThat(t.mode()).as("drone %d at %.1f m at %.1f s", id, t.relativeAltM(), t.timeS())
                    .isNotIn("LOITER", "GUIDED");
            if (t.mode().equals("AUTO")) {
                assertThat(track.subList(i, track.size())).as("drone %d down in AUTO at %.1f s, then up again",
                        id, t.timeS()).allMatch(later -> later.relativeAltM() <= 1.0);
            }
        }
    }

    /** The lines that describe the pace: the clock, the speed-up and the pacing figures. */
    private static List<String> withoutPace(Path file) throws IOException {
        List<String> kept = new ArrayList<>();
        boolean inPacing = false;
        for (String line : Files.readAllLines(file)) {
            String t = line.trim().toLowerCase(Locale.ROOT);
            if (t.startsWith("\"pacing\"")) {
                inPacing = true;
            }
            boolean pace = inPacing || t.startsWith("\"speedup\"") || t.startsWith("\"clock\"")
                    || t.startsWith("speedup =") || t.startsWith("clock =") || t.startsWith("pacing:");
            if (inPacing && t.startsWith("}")) {
                inPacing = false;
            }
            if (!pace) {
                kept.add(line.replace("\"warnings\" : [ ],", "\"warnings\" : [ ]"));
            }
        }
        return kept;
    }
}
