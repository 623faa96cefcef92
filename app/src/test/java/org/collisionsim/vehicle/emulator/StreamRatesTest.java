package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.collisionsim.vehicle.emulator.StreamRates.Stream;
import org.junit.jupiter.api.Test;

/** REQUEST_DATA_STREAM rates as {@link StreamRates} schedules them. */
class StreamRatesTest {

    private static final long MS = 1_000_000L;
    private static final int ALL = 0;
    private static final int POSITION = 6;
    private static final int EXTRA3 = 12;

    /** The times a stream is due at when polled every millisecond from 0 up to (not including) the end. */
    private static List<Long> dueTimesMs(StreamRates rates, Stream s, long fromMs, long endMs) {
        List<Long> due = new ArrayList<>();
        for (long t = fromMs; t < endMs; t++) {
            if (rates.takeDue(s, t * MS)) {
                due.add(t);
            }
        }
        return due;
    }

    @Test
    void streamsAreOffUntilRequestedThenStartAtOnceAtTheRequestedRate() {
        StreamRates rates = new StreamRates();
        assertThat(dueTimesMs(rates, Stream.POSITION, 0, 2000)).isEmpty();
        rates.request(POSITION, 4, true, 2000 * MS);
        assertThat(dueTimesMs(rates, Stream.POSITION, 2000, 3000)).containsExactly(2000L, 2250L, 2500L, 2750L);
        assertThat(dueTimesMs(rates, Stream.EXTRA3, 2000, 3000)).as("only the requested stream").isEmpty();
    }

    @Test
    void allSetsEveryStreamAndRatesAreCappedAt50Hz() {
        StreamRates rates = new StreamRates();
        rates.request(ALL, 200, true, 0);
        for (Stream s : Stream.values()) {
            assertThat(dueTimesMs(rates, s, 0, 100)).as(s.name()).containsExactly(0L, 20L, 40L, 60L, 80L);
        }
    }

    @Test
    void stopOrRateZeroTurnsAStreamOffAndAnUnknownIdChangesNothing() {
        StreamRates rates = new StreamRates();
        rates.request(ALL, 10, true, 0);
        rates.request(EXTRA3, 10, false, 0);
        rates.request(POSITION, 0, true, 0);
        rates.request(99, 0, false, 0);
        assertThat(dueTimesMs(rates, Stream.EXTRA3, 0, 1000)).isEmpty();
        assertThat(dueTimesMs(rates, Stream.POSITION, 0, 1000)).isEmpty();
        assertThat(dueTimesMs(rates, Stream.EXTRA1, 0, 1000)).hasSize(10);
    }

    @Test
    void aLongGapSendsOnceAndSkipsTheMissedSlots() {
        StreamRates rates = new StreamRates();
        rates.request(POSITION, 10, true, 0);
        assertThat(rates.takeDue(Stream.POSITION, 0)).isTrue();
        assertThat(rates.takeDue(Stream.POSITION, 1050 * MS)).as("ten slots missed, one sent").isTrue();
        assertThat(rates.takeDue(Stream.POSITION, 1050 * MS)).isFalse();
        assertThat(dueTimesMs(rates, Stream.POSITION, 1051, 1400)).containsExactly(1150L, 1250L, 1350L);
    }
}
