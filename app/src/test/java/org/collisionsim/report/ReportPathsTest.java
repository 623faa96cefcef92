package org.collisionsim.report;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/** No absolute path of the machine goes into results. */
class ReportPathsTest {

    private static final Path WORK = Path.of("/home/alice/src/collisionsim");
    private static final Path HOME = Path.of("/home/alice");

    @Test
    void aRelativePathStaysAsTyped() {
        assertThat(ReportPaths.shown(Path.of("missions/thesis/2-head-on"), WORK, HOME))
                .isEqualTo("missions/thesis/2-head-on");
    }

    @Test
    void anAbsolutePathUnderTheWorkingFolderIsMadeRelative() {
        assertThat(ReportPaths.shown(WORK.resolve("missions/thesis/../thesis/2-head-on"), WORK, HOME))
                .isEqualTo("missions/thesis/2-head-on");
        assertThat(ReportPaths.shown(WORK, WORK, HOME)).isEqualTo(".");
    }

    @Test
    void anAbsolutePathUnderHomeHidesTheUser() {
        assertThat(ReportPaths.shown(Path.of("/home/alice/flights/crossing"), WORK, HOME))
                .isEqualTo("~/flights/crossing").doesNotContain("alice");
    }

    @Test
    void anyOtherAbsolutePathKeepsOnlyItsName() {
        assertThat(ReportPaths.shown(Path.of("/srv/lab/bob/crossing"), WORK, HOME)).isEqualTo("…/crossing");
    }
}
