package org.collisionsim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.collisionsim.experiment.Outcome;
import org.collisionsim.link.Ns3Program;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/** {@code run --link ns3} as a user starts it: the ns-3 process goes with the run however the run ends. */
@Tag("ns3")
@ResourceLock(Cli.ONE_FLIGHT_AT_A_TIME)
class Ns3ChildProcessTest {

    @TempDir
    Path temp;

    @Test
    void withoutNs3TheLinkIsRefusedInOneLineNamingThePackages() throws Exception {
        // no pkg-config on the PATH: the machine has no ns-3 development files as far as the run can tell
        try (ChildCli cli = ChildCli.start(temp.resolve("log.txt"), Map.of("PATH", temp.toString()), "run",
                Cli.THESIS.resolve("2-head-on").toString(), "--link", "ns3", "--out", temp.resolve("out").toString())) {
            assertThat(cli.waitFor(60)).isEqualTo(Main.EXIT_BAD_INPUT);
            assertThat(cli.output().lines()).singleElement().asString()
                    .isEqualTo("collisionsim: --link ns3: ns-3 is not installed; on Debian: apt-get install "
                            + Ns3Program.PACKAGES);
        }
    }

    @Test
    void sigtermEndsTheNs3ProcessWithTheRun() throws Exception {
        Assumptions.assumeTrue(Ns3Program.installed(), "ns-3 is not installed");
        try (ChildCli cli = run()) {
            ProcessHandle ns3 = awaitNs3(cli);
            cli.process().destroy(); // SIGTERM
            assertThat(cli.waitFor(60)).as(cli.output()).isEqualTo(Outcome.INTERRUPTED.exitCode());
            assertThat(ns3.onExit().get(10, java.util.concurrent.TimeUnit.SECONDS).isAlive()).isFalse();
        }
    }

    @Test
    void aKilledRunLeavesNoNs3ProcessBehind() throws Exception {
        Assumptions.assumeTrue(Ns3Program.installed(), "ns-3 is not installed");
        try (ChildCli cli = run()) {
            ProcessHandle ns3 = awaitNs3(cli);
            cli.process().destroyForcibly(); // SIGKILL: no shutdown hook runs, ns-3 sees its input end
            cli.process().waitFor();
            assertThat(ns3.onExit().get(10, java.util.concurrent.TimeUnit.SECONDS).isAlive()).isFalse();
        }
    }

    private ChildCli run() throws Exception {
        // on virtual time the long crop-field survey leaves time to act
        return ChildCli.start(temp.resolve("log.txt"), "run", Cli.THESIS.resolve("6-crop-field").toString(),
                "--link", "ns3", "--protocol-config", Cli.protocolConfig(temp).toString(),
                "--out", temp.resolve("out").toString());
    }

    /** The channel's ns-3 process, once the test flies (the settings' check at start-up runs one briefly too). */
    private static ProcessHandle awaitNs3(ChildCli cli) {
        cli.awaitOutput("phase: test in progress", 120);
        cli.await("an ns-3 process", 120, () -> !ns3Of(cli).isEmpty());
        return ns3Of(cli).get(0);
    }

    private static List<ProcessHandle> ns3Of(ChildCli cli) {
        return cli.process().descendants()
                .filter(p -> p.info().command().orElse("").endsWith("radio-lockstep")).toList();
    }
}
