package org.collisionsim.protocol.dtn;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.ByteBuffer;
import java.util.List;
import java.util.stream.LongStream;
import org.collisionsim.api.Radio;
import org.junit.jupiter.api.Test;

/** The datagrams read back as written, within the radio's payload, and anything else refused. */
class WireTest {

    @Test
    void everyFrameReadsBackAsWritten() {
        assertThat(Wire.read(Wire.hello(-42, 7))).isEqualTo(new Wire.Hello(-42, 7));
        assertThat(Wire.read(Wire.summaryRequest())).isEqualTo(new Wire.SummaryRequest());
        Message m = new Message(new MessageId(65535, Integer.MAX_VALUE), 3, 123_456_789_012L, 300_000_000_000L,
                Wire.MAX_BODY_BYTES, 7);
        ByteBuffer data = Wire.data(m, 65535);
        assertThat(data.remaining()).isEqualTo(Radio.MAX_PAYLOAD_BYTES);
        assertThat(Wire.read(data)).isEqualTo(new Wire.Data(m, 65535));
    }

    @Test
    void aSummaryVectorTooLongForOneDatagramGoesInPartsThatEachFit() {
        long[] entries = LongStream.rangeClosed(1, 500)
                .map(i -> MessageStore.entry(new MessageId((int) (i % 7) + 1, (int) i).key(), i % 3 == 0)).toArray();
        List<ByteBuffer> parts = Wire.summary(99, entries);
        assertThat(parts).hasSize(3); // 242 + 242 + 16
        assertThat(parts).allSatisfy(p -> assertThat(p.remaining()).isLessThanOrEqualTo(Radio.MAX_PAYLOAD_BYTES));
        Neighbour n = new Neighbour(2);
        long[] whole = null;
        for (int i = parts.size() - 1; i >= 0; i--) { // in any order
            Wire.SummaryPart p = (Wire.SummaryPart) Wire.read(parts.get(i));
            assertThat(p.digest()).isEqualTo(99);
            whole = n.part(p);
            assertThat(whole == null).isEqualTo(i > 0);
        }
        assertThat(whole).containsExactly(entries);
        assertThat(Wire.summary(5, new long[0])).singleElement()
                .satisfies(b -> assertThat(((Wire.SummaryPart) Wire.read(b)).entries()).isEmpty());
    }

    @Test
    void bytesThatAreNoFrameAreRefused() {
        assertThat(Wire.read(ByteBuffer.allocate(0))).isNull();
        assertThat(Wire.read(ByteBuffer.wrap(new byte[] {'x', 1, 2}))).isNull();
        assertThat(Wire.read(ByteBuffer.wrap(new byte[] {'h', 1, 2}))).isNull();
        assertThat(Wire.read(ByteBuffer.wrap(new byte[] {'q', 0}))).isNull();
        assertThat(Wire.read(ByteBuffer.wrap(new byte[] {'m', 0, 0}))).isNull();
        ByteBuffer badPart = Wire.summary(1, new long[] {MessageStore.entry(new MessageId(1, 1).key(), false)}).get(0);
        badPart.put(9, (byte) 3); // part 3 of 1
        assertThat(Wire.read(badPart)).isNull();
        ByteBuffer noSource = Wire.data(new Message(new MessageId(1, 1), 2, 0, 1_000_000, 0, 0), 0);
        noSource.putShort(1, (short) 0); // drone 0 is nobody
        assertThat(Wire.read(noSource)).isNull();
    }
}
