package org.collisionsim.vehicle.emulator;

import java.util.ArrayList;
import java.util.List;

/**
 * The payloads the copter has queued for its ground station, in the order they were produced. Every role writes to
 * the same outbox so that the order on the link is the order things happened in, as on one SITL serial port.
 */
final class Outbox {

    private final List<Object> queued = new ArrayList<>();

    void send(Object payload) {
        queued.add(payload);
    }

    /** The payloads queued since the last call, oldest first. */
    List<Object> drain() {
        if (queued.isEmpty()) {
            return List.of();
        }
        List<Object> out = new ArrayList<>(queued);
        queued.clear();
        return out;
    }
}
