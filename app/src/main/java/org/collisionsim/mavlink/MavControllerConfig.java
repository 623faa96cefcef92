package org.collisionsim.mavlink;

import java.net.InetSocketAddress;
import java.time.Duration;

/**
 * Settings of the {@link MavController}.
 *
 * @param udpBind           where the controller's UDP socket binds (port 0: any free port)
 * @param commandTimeout    simulated time to wait for an answer before re-sending an order (at least 0.4 s of
 *                          wall time, so a busy CPU at a high speed-up is not taken for a lost answer)
 * @param retries           re-sends of an unanswered order before it fails with TIMEOUT
 * @param streamRateHz      rate asked for every telemetry stream (REQUEST_DATA_STREAM)
 * @param tcpConnectTimeout wall time to keep trying to connect to a TCP vehicle that may not listen yet
 * @param armRetryWindow    simulated time during which a refused arming is tried again (pre-arm checks pending)
 * @param linkTimeout       simulated silence after which a drone's orders fail with LINK_LOST
 */
public record MavControllerConfig(InetSocketAddress udpBind, Duration commandTimeout, int retries, int streamRateHz,
                                  Duration tcpConnectTimeout, Duration armRetryWindow, Duration linkTimeout) {

    public MavControllerConfig {
        if (retries < 0 || streamRateHz <= 0) {
            throw new IllegalArgumentException("retries must be >= 0 and streamRateHz > 0");
        }
    }

    public MavControllerConfig(InetSocketAddress udpBind, Duration commandTimeout, int retries, int streamRateHz,
                               Duration tcpConnectTimeout) {
        this(udpBind, commandTimeout, retries, streamRateHz, tcpConnectTimeout, Duration.ofSeconds(30),
                Duration.ofSeconds(10));
    }

    public MavControllerConfig withUdpBind(InetSocketAddress bind) {
        return new MavControllerConfig(bind, commandTimeout, retries, streamRateHz, tcpConnectTimeout, armRetryWindow,
                linkTimeout);
    }

    public static MavControllerConfig defaults() {
        return new MavControllerConfig(new InetSocketAddress("127.0.0.1", 0), Duration.ofMillis(1500), 10, 10,
                Duration.ofSeconds(60));
    }
}
