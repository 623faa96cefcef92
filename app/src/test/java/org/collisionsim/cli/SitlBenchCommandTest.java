package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.collisionsim.vehicle.sitl.RealSitl;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code bench flight --backend sitl}: real arducopter processes, in real time, through the whole lifecycle. */
@Tag("sitl")
class SitlBenchCommandTest {

    @TempDir
    Path temp;

    @Test
    void flightOnSitlReportsTheVehiclesOwnPace() {
        String out = BenchCommandTest.run("bench", "flight", "--backend", "sitl", "--sitl-bin",
                RealSitl.binaryOrSkip().toString(), "--drones", "2", "--duration", "15", "--out", temp.toString());
        assertThat(out).contains("2 SITL drones", "outcome:                   completed",
                "clock:                     scaled");
        assertThat(BenchCommandTest.figure(out, "window")).isBetween(14.9, 16.0);
        assertThat(BenchCommandTest.figure(out, "real-time ratio")).isBetween(0.8, 1.2);
        // SITL at speed-up 1 on this machine keeps up: its own clock runs with the run's
        assertThat(BenchCommandTest.figure(out, "vehicle time ratio")).isBetween(0.9, 1.1);
        assertThat(BenchCommandTest.figure(out, "controller frames dropped")).isZero();
    }
}
