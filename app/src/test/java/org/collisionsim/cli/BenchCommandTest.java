package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;
import org.collisionsim.report.RunPlots;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;
import picocli.CommandLine;

/** Short benchmark runs: the figures are printed and add up. No timing is asserted. */
class BenchCommandTest {

    static String run(String... args) {
        StringWriter text = new StringWriter();
        int code = new CommandLine(new Main()).setOut(new PrintWriter(text, true)).execute(args);
        assertThat(code).as(text.toString()).isZero();
        return text.toString();
    }

    /** The first number after a label, e.g. "real-time ratio:   0.998 (...)". */
    static double figure(String output, String label) {
        Matcher m = Pattern.compile(Pattern.quote(label) + ":\\s+([-0-9.]+)").matcher(output);
        assertThat(m.find()).as(label + " in\n" + output).isTrue();
        return Double.parseDouble(m.group(1));
    }

    @Test
    void flightPrintsSaneFigures() {
        String out = run("bench", "flight", "--drones", "3", "--speedup", "10", "--duration", "5");
        assertThat(out).contains("outcome:                   completed");
        assertThat(figure(out, "drones")).isEqualTo(3);
        assertThat(figure(out, "window")).isBetween(4.9, 6.0);
        // A ratio is simulated over wall time: a loaded machine lowers it, nothing can push it far above 1.
        assertThat(figure(out, "real-time ratio")).isPositive().isLessThanOrEqualTo(1.2);
        // paced on the one loop: how late events ran is measured, never negative
        assertThat(figure(out, "late events")).isNotNegative();
        assertThat(figure(out, "CPU per drone")).isPositive();
        assertThat(figure(out, "resident MB per drone")).isPositive();
        // At most 3 drones x (five 10 Hz streams, one of them two messages, plus a heartbeat) x 10 simulated s
        // per wall s, give or take the burst at each window edge; fewer when the machine falls behind.
        assertThat(figure(out, "telemetry received")).isPositive().isLessThanOrEqualTo(3 * 61 * 10 * 1.5);
        assertThat(figure(out, "controller frames dropped")).isZero();
    }

    @Test
    void linkPrintsDeliveryAgainstDistanceAndUnderContention() {
        String out = run("bench", "link", "--link", "csma:logdistance", "--drones", "2,20", "--seconds", "2");
        assertThat(out).contains("bench link: csma:logdistance, seed 1");
        // ns-3's default path loss with 5 dBi antennas: everything within 110 m, nothing beyond
        assertThat(out).containsPattern("\\n +50 m +100\\.0 %\\n").containsPattern("\\n +150 m +0\\.0 %\\n");
        // 2 s at 5 Hz: 10 frames a drone, all heard by the other within 100 m
        assertThat(out).containsPattern("\\n +2 +20 +100\\.0% ").containsPattern("\\n +20 +200 ");
    }

    @Test
    void linkMeasuresEveryLinkGivenAndPlotsTheirDeliveryBesideTheThesisCurve(@TempDir Path temp) throws Exception {
        Path png = temp.resolve("delivery.png");
        String out = run("bench", "link", "--link", "fixed:120", "--link", "unrestricted", "--drones", "2",
                "--seconds", "1", "--plot", png.toString());
        assertThat(out).contains("bench link: fixed:120, seed 1", "bench link: unrestricted, seed 1",
                "plot written to " + png);
        assertThat(out.indexOf("bench link: unrestricted")).isGreaterThan(out.indexOf("bench link: fixed:120"));
        assertThat(out).containsPattern("\\n +100 m +100\\.0 %\\n +150 m +0\\.0 %\\n");
        BufferedImage image = ImageIO.read(png.toFile());
        assertThat(image.getWidth()).isEqualTo(RunPlots.WIDTH_PX);
        assertThat(image.getHeight()).isEqualTo(RunPlots.HEIGHT_PX);
    }

    @Test
    void flightOnVirtualTimeRunsAsFastAsTheCpuAllows() {
        String out = run("bench", "flight", "--drones", "3", "--duration", "30");
        assertThat(out).contains("outcome:                   completed", "clock:                     virtual");
        assertThat(figure(out, "window")).isBetween(29.9, 31.0);
        // every position report arrives on virtual time, and three drones fly far faster than real time
        assertThat(figure(out, "real-time ratio")).isBetween(0.98, 1.02);
        assertThat(figure(out, "speed-up")).isGreaterThan(1.0);
        assertThat(figure(out, "controller frames dropped")).isZero();
    }

    @Test
    @ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
    void batteryPrintsItsWallCpuAndSimulatedTimeOnBothClocks(@TempDir Path temp) throws Exception {
        Path dir = temp.resolve("battery");
        Cli.copyScenario("1-perpendicular", dir);
        String out = run("bench", "battery", dir.toString(), "--versus-scaled", Cli.SPEEDUP, "--jobs", "2",
                "--protocol-config", Cli.protocolConfig(temp).toString(), "--out", temp.resolve("out").toString());
        assertThat(out).contains("virtual time", "speed-up " + Double.parseDouble(Cli.SPEEDUP));
        assertThat(temp.resolve("out").resolve("scaled").resolve("battery.json")).isNotEmptyFile();
        // the scaled figures come last
        out = out.substring(out.lastIndexOf("runs:"));
        assertThat(Files.readString(temp.resolve("out").resolve("battery.log"))).doesNotContain("aborted", "FAILED");
        assertThat(figure(out, "runs")).isEqualTo(2);
        double wall = figure(out, "wall");
        assertThat(wall).isPositive();
        assertThat(figure(out, "CPU")).isPositive();
        // two runs of some 3 simulated minutes each (1-perpendicular: 166 s, as on SITL)
        double sim = figure(out, "simulated test time");
        assertThat(sim).isBetween(2 * 160.0, 2 * 250.0);
        // at speed-up 15 on two workers, never more than 2 × 15 simulated s of test per wall s
        assertThat(sim / wall).isLessThanOrEqualTo(30.0);
    }

    @Test
    void badNumbersAreInputErrors() {
        assertThat(Main.execute("bench", "flight", "--drones", "0")).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(Main.execute("bench", "flight", "--drones", "2", "--speedup", "-1")).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(Main.execute("bench", "flight", "--drones", "2", "--clock", "virtual", "--speedup", "2"))
                .isEqualTo(Main.EXIT_BAD_INPUT);
    }
}
