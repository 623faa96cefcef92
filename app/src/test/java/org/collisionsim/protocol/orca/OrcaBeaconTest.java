package org.collisionsim.protocol.orca;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.ByteBuffer;
import org.collisionsim.api.Parameter;
import org.junit.jupiter.api.Test;

/** The beacon on the air, and the plug-in's parameters as the engine checks them when it loads. */
class OrcaBeaconTest {

    @Test
    void aBeaconReadsBackAndAnythingElseIsNone() {
        OrcaBeacon b = new OrcaBeacon(3, 123_456_789L, 728009.37, 4373811.96, 20.5, -2.5, 9.75);
        ByteBuffer wire = b.encode();
        assertThat(wire.remaining()).isEqualTo(OrcaBeacon.BYTES).isEqualTo(53);
        assertThat(OrcaBeacon.decode(wire)).isEqualTo(b);
        assertThat(wire.position()).as("left as it was").isZero();

        assertThat(OrcaBeacon.decode(ByteBuffer.allocate(10))).isNull();
        ByteBuffer tagged = b.encode();
        tagged.put(0, (byte) 'X');
        assertThat(OrcaBeacon.decode(tagged)).isNull();
        ByteBuffer nan = new OrcaBeacon(3, 0, Double.NaN, 0, 0, 0, 0).encode();
        assertThat(OrcaBeacon.decode(nan)).isNull();
    }

    @Test
    void everyDefaultIsAValueAFileCouldHold() throws Exception {
        for (Parameter p : new OrcaFactory().parameters()) {
            assertThat(p.problem(p.defaultValue())).as(p.key()).isNull();
        }
        assertThat(new OrcaFactory().configure(null).parameters()).containsEntry("orca.radiusM", "4")
                .containsEntry("orca.timeHorizonS", "5").containsEntry("orca.periodMs", "200");
        assertThat(new OrcaFactory().configure(null).avoidsCollisions()).isTrue();
    }
}
