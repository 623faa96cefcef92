package org.collisionsim.protocol.orca;

import java.nio.BufferUnderflowException;
import java.nio.ByteBuffer;

/**
 * What a drone broadcasts: its id, when its position was measured, the position (UTM east, north, altitude) and
 * its horizontal velocity (north, east); 53 bytes, a leading tag to tell it from anything else on the air.
 */
record OrcaBeacon(int droneId, long positionNanos, double eastM, double northM, double altM, double northMps,
                  double eastMps) {

    static final byte TAG = 'O';
    static final int BYTES = 1 + 4 + 8 + 5 * 8;

    ByteBuffer encode() {
        ByteBuffer b = ByteBuffer.allocate(BYTES);
        b.put(TAG).putInt(droneId).putLong(positionNanos).putDouble(eastM).putDouble(northM).putDouble(altM)
                .putDouble(northMps).putDouble(eastMps);
        return b.flip();
    }

    /** The beacon in {@code payload}, or null when it is none (wrong tag, size or a number that is not finite). */
    static OrcaBeacon decode(ByteBuffer payload) {
        ByteBuffer b = payload.duplicate();
        if (b.remaining() != BYTES) {
            return null;
        }
        try {
            if (b.get() != TAG) {
                return null;
            }
            OrcaBeacon o = new OrcaBeacon(b.getInt(), b.getLong(), b.getDouble(), b.getDouble(), b.getDouble(),
                    b.getDouble(), b.getDouble());
            return Double.isFinite(o.eastM + o.northM + o.altM + o.northMps + o.eastMps) ? o : null;
        } catch (BufferUnderflowException e) {
            return null;
        }
    }
}
