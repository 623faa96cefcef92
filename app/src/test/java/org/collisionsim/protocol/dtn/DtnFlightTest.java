package org.collisionsim.protocol.dtn;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.collisionsim.cli.Main;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * Both routers flown through the engine on virtual time: missions/multi/4-compass, four drones that meet once in
 * the middle, over each link model of {@code -Ddtn.links} (by default fixed:150 and csma; docs/protocols.md's table
 * adds 80211a and ns3). The run-level figures of each run go to target/dtn-figures.md.
 */
@ResourceLock("collisionsim-emulated-flights")
class DtnFlightTest {

    @TempDir
    Path temp;

    @Test
    void bothRoutersDeliverOverEveryLinkAndTheirFiguresAddUp() throws Exception {
        List<String> rows = new ArrayList<>();
        for (String link : System.getProperty("dtn.links", "fixed:150,csma").split(",")) {
            for (String protocol : List.of(EpidemicFactory.NAME, SprayAndWaitFactory.NAME)) {
                Path out = temp.resolve(protocol + "-" + link.replace(':', '_'));
                StringWriter err = new StringWriter();
                int exit = Main.execute(new PrintWriter(new StringWriter(), true), new PrintWriter(err, true), "run",
                        "missions/multi/4-compass", "--protocol", protocol, "--link", link, "--collisions", "record",
                        "--out", out.toString());
                assertThat(exit).as(err.toString()).isZero();
                assertThat(Files.readString(out.resolve("summary.txt"))).contains("outcome:             completed");
                DtnRunFigures f = DtnRunFigures.read(out);
                String what = protocol + " over " + link;
                // four drones at one message per 10 s on average for the 166 s of the test
                assertThat(f.created()).as(what).isBetween(40L, 100L);
                assertThat(f.delivered()).as(what).isPositive().isLessThanOrEqualTo(f.created());
                assertThat(f.latenciesS()).as(what).hasSize((int) f.delivered())
                        .allSatisfy(l -> assertThat(l).isBetween(0.0, 300.0));
                assertThat(f.relayed()).as(what).isGreaterThanOrEqualTo(f.delivered());
                assertThat(f.droppedBuffer()).as(what + ": 100 messages never fill").isZero();
                rows.add(f.row());
            }
        }
        String table = DtnRunFigures.header() + "\n" + String.join("\n", rows) + "\n";
        Files.writeString(Path.of("target", "dtn-figures.md"), table);
        System.out.println(table);
    }
}
