package org.collisionsim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.concurrent.atomic.AtomicLong;
import org.collisionsim.battery.PlannedRun;
import org.collisionsim.battery.RunTask;
import org.collisionsim.experiment.Phase;
import org.junit.jupiter.api.Test;

class BatteryProgressTest {

    private final AtomicLong nowNs = new AtomicLong(1_000);
    private final BatteryProgress progress = new BatteryProgress(4, nowNs::get);

    private static PlannedRun run(int index) {
        return new PlannedRun(index, "2-head-on", "/m/2-head-on", index % 2 == 0, 1, "2-head-on/x" + index);
    }

    @Test
    void theTimeLeftIsThePaceSoFarOverTheRunsLeft() {
        progress.phase(run(1), Phase.STARTING);
        progress.phase(run(0), Phase.TEST_IN_PROGRESS);
        nowNs.addAndGet(Duration.ofSeconds(30).toNanos());
        BatteryProgress.View before = progress.view();
        assertThat(before.timeLeft()).isNull();
        assertThat(before.elapsed()).isEqualTo(Duration.ofSeconds(30));
        assertThat(before.running()).containsExactly("#0 2-head-on seed 1 with avoidance (test in progress)",
                "#1 2-head-on seed 1 without avoidance (starting vehicles)");

        progress.finished(new RunTask.Done(run(0), null, "port taken"));
        nowNs.addAndGet(Duration.ofSeconds(10).toNanos());
        BatteryProgress.View after = progress.view();
        assertThat(after.finished()).isEqualTo(1);
        assertThat(after.notCompleted()).isEqualTo(1);
        // 40 s for one run of four: 120 s left
        assertThat(after.timeLeft()).isEqualTo(Duration.ofSeconds(120));
        assertThat(after.running()).containsExactly("#1 2-head-on seed 1 without avoidance (starting vehicles)");
    }

    @Test
    void durationsReadAsAPersonWouldSayThem() {
        assertThat(BatteryProgress.format(Duration.ofMillis(42_400))).isEqualTo("42 s");
        assertThat(BatteryProgress.format(Duration.ofSeconds(185))).isEqualTo("3 min 05 s");
        assertThat(BatteryProgress.format(Duration.ofSeconds(3720))).isEqualTo("1 h 02 min");
    }
}
