package org.collisionsim.vehicle.sitl;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.MavlinkMessage;
import io.dronefleet.mavlink.minimal.Heartbeat;
import java.io.IOException;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.collisionsim.api.GeoPoint;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Against the real ArduCopter SITL named by ARDUCOPTER_BIN; skipped without it. */
@Tag("sitl")
class SitlBackendSitlTest {

    private static final Duration HEARTBEAT_WITHIN = Duration.ofSeconds(30);

    @TempDir
    Path workRoot;
    private Path binary;

    @BeforeEach
    void needsSitl() {
        binary = RealSitl.binaryOrSkip();
    }

    @Test
    void twoDronesBootSpeakMavlinkWithTheirOwnSystemIdsAndStopCleanly() throws Exception {
        ProcessHandle first;
        ProcessHandle second;
        try (SitlBackend backend = new SitlBackend(binary, Path.of("config/sitl-defaults.param"), workRoot, 1);
                SitlVehicle one = backend.create(1, new GeoPoint(39.48002291664762, -0.349832986208919, 0), 90, null);
                SitlVehicle two = backend.create(2, new GeoPoint(39.48678405952241, -0.3412982989545824, 0), 180,
                        null)) {
            one.start();
            two.start();
            first = one.processHandle();
            second = two.processHandle();
            assertThat(firstHeartbeat(one).getOriginSystemId()).isEqualTo(1);
            assertThat(firstHeartbeat(two).getOriginSystemId()).isEqualTo(2);
            assertThat(one.died()).isNotDone();
        }
        assertThat(ProcessTree.ended(first)).isTrue();
        assertThat(ProcessTree.ended(second)).isTrue();
        for (int id = 1; id <= 2; id++) {
            assertThat(Files.size(workRoot.resolve("sitl-" + id + ".log"))).isPositive();
            assertThat(workRoot.resolve("sitl-" + id + "/eeprom.bin")).exists();
        }
    }

    private static MavlinkMessage<?> firstHeartbeat(SitlVehicle vehicle) throws IOException {
        long deadline = System.nanoTime() + HEARTBEAT_WITHIN.toNanos();
        try (Socket socket = new Socket()) {
            socket.connect(vehicle.endpoint().address(), 2000);
            socket.setSoTimeout((int) HEARTBEAT_WITHIN.toMillis());
            MavlinkConnection connection = MavlinkConnection.create(socket.getInputStream(), socket.getOutputStream());
            while (System.nanoTime() < deadline) {
                MavlinkMessage<?> message = connection.next();
                if (message == null) {
                    throw new IOException("SITL closed the connection");
                }
                if (message.getPayload() instanceof Heartbeat) {
                    return message;
                }
            }
        } catch (SocketTimeoutException e) {
            // Falls through to the failure below.
        }
        throw new AssertionError("no HEARTBEAT from drone " + vehicle.droneId() + " within " + HEARTBEAT_WITHIN);
    }
}
