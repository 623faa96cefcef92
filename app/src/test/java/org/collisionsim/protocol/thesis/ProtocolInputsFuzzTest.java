package org.collisionsim.protocol.thesis;

import static org.assertj.core.api.Assertions.assertThat;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.nio.ByteBuffer;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import org.collisionsim.mission.HostileInput;
import org.junit.jupiter.api.Timeout;

/**
 * Hostile protocol inputs: a protocol-properties file (a config or the one-line InputException) and a datagram
 * on the Broker's port (a beacon or empty; a decoded beacon encodes back to the same bytes, so nothing of a
 * datagram is silently reinterpreted). Corpus in src/test/resources/org/collisionsim/protocol/thesis/
 * ProtocolInputsFuzzTestInputs/.
 */
@Timeout(value = 10, unit = TimeUnit.SECONDS)
class ProtocolInputsFuzzTest {

    private final HostileInput properties = new HostileInput("protocol.properties");

    @FuzzTest(maxDuration = "30s")
    void protocolProperties(byte[] content) {
        properties.check(content, ProtocolConfigLoader::load);
    }

    @FuzzTest(maxDuration = "30s")
    void beaconDatagram(byte[] datagram) {
        Optional<Beacon> beacon = BeaconCodec.decode(ByteBuffer.wrap(datagram));
        if (beacon.isPresent()) {
            assertThat(BeaconCodec.encode(beacon.get())).isEqualTo(datagram);
            assertThat(beacon.get().points()).allSatisfy(p -> assertThat(Float.isFinite(p.x())
                    && Float.isFinite(p.y()) && Float.isFinite(p.z())).isTrue());
        }
    }
}
