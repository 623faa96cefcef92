package org.collisionsim.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.collisionsim.api.Overlay;
import org.collisionsim.report.RunResult;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * The engine's seam for the desktop: a manual control holds the run at the two ready phases until granted, the
 * listener gets the run's description and immutable snapshots with the protocol's view, and a stop ends the run as
 * interrupted with its results written.
 */
@ResourceLock(Flights.ONE_FLIGHT_AT_A_TIME)
class RunControlTest {

    @TempDir
    Path temp;

    @Test
    void manualRunWaitsForItsButtonsShowsSnapshotsAndStopsAsInterrupted() throws Exception {
        RunControl control = RunControl.manual();
        List<Phase> phases = new CopyOnWriteArrayList<>();
        BlockingQueue<Phase> entered = new LinkedBlockingQueue<>();
        List<FleetSnapshot> snapshots = new CopyOnWriteArrayList<>();
        AtomicReference<RunInfo> info = new AtomicReference<>();
        AtomicReference<RunResult> finished = new AtomicReference<>();
        Flights.Log log = new Flights.Log() {
            @Override
            public void phase(Phase phase, double simS) {
                super.phase(phase, simS);
                phases.add(phase);
                entered.add(phase);
            }

            @Override
            public void runStarted(RunInfo i) {
                info.set(i);
            }

            @Override
            public long snapshotPeriodMs() {
                return 500;
            }

            @Override
            public void snapshot(FleetSnapshot s) {
                snapshots.add(s);
                // stop once both drones have flown a little of the test
                if (s.testTimeS() > 20) {
                    control.stop("window closed");
                }
            }

            @Override
            public void finished(RunResult result) {
                finished.set(result);
            }
        };
        Path out = temp.resolve("out");
        AtomicReference<Boolean> heldBeforeTakeOff = new AtomicReference<>();
        Thread buttons = new Thread(() -> {
            awaitPhase(entered, Phase.READY_TO_FLY);
            // held there: no take-off without the button
            heldBeforeTakeOff.set(!phases.contains(Phase.TAKING_OFF));
            control.takeOff();
            awaitPhase(entered, Phase.READY_TO_BEGIN);
            control.startTest();
        });
        buttons.start();
        RunResult r = new Runner().run(Flights.scaled(Flights.spec(Flights.scenario("2-head-on"), temp, out, true,
                Experiment.CollisionPolicy.STOP)), log, control);
        buttons.join(10_000);
        assertThat(heldBeforeTakeOff.get()).isTrue();

        assertThat(r.outcome()).as(log::toString).isEqualTo("interrupted");
        assertThat(r.abortReason()).isEqualTo("window closed");
        assertThat(finished.get()).isSameAs(r);
        assertThat(out.resolve("summary.json")).exists();
        assertThat(info.get().missions()).containsOnlyKeys(1, 2);
        assertThat(info.get().missions().get(1)).hasSizeGreaterThanOrEqualTo(2);
        assertThat(info.get().collisionDistanceM()).isEqualTo(5.0);

        FleetSnapshot flying = snapshots.stream().filter(s -> s.testTimeS() > 5).findFirst().orElseThrow();
        assertThat(flying.phase()).isEqualTo(Phase.TEST_IN_PROGRESS);
        assertThat(flying.drones()).extracting(DroneSnapshot::id).containsExactly(1, 2);
        DroneSnapshot d1 = flying.drones().get(0);
        assertThat(d1.hasPosition()).isTrue();
        assertThat(d1.armed()).isTrue();
        assertThat(d1.protocol().state()).isNotEmpty();
        assertThat(d1.protocol().overlays()).extracting(Overlay::label)
                .contains("risk distance", "own predicted route", "predicted route of drone 2 as received");
        // the last snapshot comes after the landings the stop ordered
        assertThat(snapshots.get(snapshots.size() - 1).phase()).isEqualTo(Phase.SHUTTING_DOWN);
    }

    private static void awaitPhase(BlockingQueue<Phase> entered, Phase phase) {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        try {
            for (Phase p = null; p != phase; ) {
                p = entered.poll(deadline - System.nanoTime(), TimeUnit.NANOSECONDS);
                if (p == null) {
                    throw new AssertionError("never reached " + phase);
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new AssertionError(e);
        }
    }
}
