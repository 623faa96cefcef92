package org.collisionsim.vehicle.emulator;

import io.dronefleet.mavlink.common.MavDataStream;
import io.dronefleet.mavlink.util.EnumValue;

/**
 * When each telemetry stream is due (ArduPilot 3.5's REQUEST_DATA_STREAM handling): a stream is off until it is
 * requested, then sent at the requested rate (at most {@link #MAX_RATE_HZ}) starting at once; rate 0 or stop turns it
 * off. After a long advance a stream sends once and skips the slots it missed instead of bursting.
 */
final class StreamRates {

    /** The streams the emulator sends, in the order one due at the same time goes out. */
    enum Stream {
        EXTENDED_STATUS(MavDataStream.MAV_DATA_STREAM_EXTENDED_STATUS),
        POSITION(MavDataStream.MAV_DATA_STREAM_POSITION),
        EXTRA1(MavDataStream.MAV_DATA_STREAM_EXTRA1),
        EXTRA2(MavDataStream.MAV_DATA_STREAM_EXTRA2),
        EXTRA3(MavDataStream.MAV_DATA_STREAM_EXTRA3);

        private final int id;

        Stream(MavDataStream stream) {
            this.id = EnumValue.of(stream).value();
        }
    }

    static final int MAX_RATE_HZ = 50;
    private static final long SECOND_NANOS = 1_000_000_000L;
    private static final int ALL = EnumValue.of(MavDataStream.MAV_DATA_STREAM_ALL).value();

    private final long[] periodNanos = new long[Stream.values().length];
    private final long[] nextNanos = new long[Stream.values().length];

    /**
     * REQUEST_DATA_STREAM.
     *
     * @param streamId MAV_DATA_STREAM id; ALL sets every stream, an id the emulator does not send changes nothing
     * @param rateHz   requested rate
     * @param start    false (start_stop 0) stops the stream
     */
    void request(int streamId, int rateHz, boolean start, long nowNanos) {
        int hz = Math.min(MAX_RATE_HZ, rateHz);
        long period = !start || hz <= 0 ? 0 : SECOND_NANOS / hz;
        for (Stream s : Stream.values()) {
            if (streamId == ALL || streamId == s.id) {
                periodNanos[s.ordinal()] = period;
                nextNanos[s.ordinal()] = nowNanos;
            }
        }
    }

    /** Whether the stream is due now; if it is, its next slot is taken. */
    boolean takeDue(Stream s, long nowNanos) {
        int i = s.ordinal();
        long period = periodNanos[i];
        if (period <= 0 || nowNanos < nextNanos[i]) {
            return false;
        }
        nextNanos[i] += period;
        if (nextNanos[i] <= nowNanos) {
            nextNanos[i] = nowNanos + period;
        }
        return true;
    }
}
