package org.collisionsim.mission;

import org.collisionsim.api.InputException;
import org.collisionsim.api.TextFiles;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatCode;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Inputs built to exhaust memory or time are refused quickly, with the one-line InputException. */
class OversizedInputTest {

    @TempDir
    Path dir;

    private Path kmlWithPoints(String name, int points) throws IOException {
        Path file = dir.resolve(name);
        try (Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write("<kml><Placemark><LineString><coordinates>\n");
            for (int i = 0; i < points; i++) {
                w.write("0,0 ");
            }
            w.write("\n</coordinates></LineString></Placemark></kml>\n");
        }
        return file;
    }

    @Test
    void aKmlWithMillionsOfPointsIsRefusedBeforeItIsParsed() throws IOException {
        Path file = kmlWithPoints("millions.kml", 2_000_000);
        long start = System.nanoTime();
        assertThatThrownBy(() -> new KmlReader().read(file)).isInstanceOf(InputException.class)
                .hasMessage(file + ": larger than 4 MiB: not a mission, speeds or configuration file");
        assertThat(Duration.ofNanos(System.nanoTime() - start)).isLessThan(Duration.ofSeconds(2));
    }

    @Test
    void aKmlWithMoreItemsThanAVehicleTakesIsRefusedAtTheItem() throws IOException {
        Path file = kmlWithPoints("many.kml", InputFiles.MAX_ITEMS + 1);
        assertThat(Files.size(file)).isLessThan(TextFiles.MAX_FILE_BYTES);
        assertThatThrownBy(() -> new KmlReader().read(file)).isInstanceOf(InputException.class)
                .hasMessage(file + ":2: more than 65000 mission items in one file");
    }

    @Test
    void aWaypointFileWithMoreItemsThanAVehicleTakesIsRefused() throws IOException {
        Path file = dir.resolve("many.waypoints");
        StringBuilder text = new StringBuilder("QGC WPL 110\n");
        for (int i = 0; i <= InputFiles.MAX_ITEMS + 1; i++) {
            text.append(i).append(" 0 3 16 0 0 0 0 1 1 10 1\n");
        }
        Files.writeString(file, text);
        assertThatThrownBy(() -> new QgcWplReader().read(file)).isInstanceOf(InputException.class)
                .hasMessage(file + ": more than 65000 mission items in one file");
    }

    @Test
    void aBillionLaughsKmlIsRefusedAtItsDoctype() throws IOException {
        Path file = dir.resolve("laughs.kml");
        StringBuilder dtd = new StringBuilder("<?xml version=\"1.0\"?>\n<!DOCTYPE kml [\n<!ENTITY l0 \"lol\">\n");
        for (int i = 1; i <= 9; i++) {
            dtd.append("<!ENTITY l").append(i).append(" \"").append(("&l" + (i - 1) + ";").repeat(10)).append("\">\n");
        }
        Files.writeString(file, dtd + "]>\n<kml><Placemark><name>&l9;</name><LineString><coordinates>0,0"
                + "</coordinates></LineString></Placemark></kml>\n");
        assertThatThrownBy(() -> new KmlReader().read(file)).isInstanceOf(InputException.class)
                .hasMessage(file + ":13: a DOCTYPE is not allowed in KML");
    }

    @Test
    void anExternalEntityIsNeverRead() throws IOException {
        Path secret = dir.resolve("secret.txt");
        Files.writeString(secret, "do-not-leak");
        Path file = dir.resolve("xxe.kml");
        Files.writeString(file, "<?xml version=\"1.0\"?>\n<!DOCTYPE kml [<!ENTITY x SYSTEM \"" + secret.toUri()
                + "\">]>\n<kml><Placemark><name>&x;</name><LineString><coordinates>0,0</coordinates></LineString>"
                + "</Placemark></kml>\n");
        assertThatThrownBy(() -> new KmlReader().read(file)).isInstanceOf(InputException.class)
                .hasMessageContaining("DOCTYPE").hasMessageNotContaining("do-not-leak");
    }

    @Test
    void aTerminalEscapeInAFileIsShownEscapedOnOneLine() throws IOException {
        Path file = dir.resolve("speeds.txt");
        Files.writeString(file, "10\n\u001b[2J\u001b]0;owned\u0007\n");
        assertThatThrownBy(() -> new SpeedsReader().read(file)).isInstanceOf(InputException.class)
                .hasMessageContaining("\\u001b[2J").hasMessageNotContaining("\u001b");
    }

    @Test
    void binaryBytesAreNotUtf8Text() throws IOException {
        Path file = dir.resolve("speeds.txt");
        Files.write(file, new byte[] {'1', '0', '\n', (byte) 0xC3, (byte) 0x28});
        assertThatThrownBy(() -> new SpeedsReader().read(file)).isInstanceOf(InputException.class)
                .hasMessage(file + ":2: not UTF-8 text");
    }

    @Test
    void aFileJustUnderTheLimitIsStillRead() throws IOException {
        Path file = dir.resolve("speeds.txt");
        Files.writeString(file, "10\n" + "#".repeat((int) TextFiles.MAX_FILE_BYTES - 10) + "\n");
        assertThatCode(() -> new SpeedsReader().read(file)).doesNotThrowAnyException();
    }
}
