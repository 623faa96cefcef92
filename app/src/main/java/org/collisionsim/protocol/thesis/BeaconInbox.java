package org.collisionsim.protocol.thesis;

import java.time.Duration;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.collisionsim.api.Datagram;

/**
 * The beacons a drone holds of the others (SPEC §8): the newest of each sender by sequence, until it is older than
 * the expiration (t1) from its arrival; then its sender is gone (landed, out of range), and a sender that
 * restarted its sequence is heard again. A datagram that is not a beacon is counted and skipped.
 */
final class BeaconInbox {

    private final long expirationNanos;
    private final Map<Integer, TimedBeacon> newest = new LinkedHashMap<>();
    private long malformed;

    BeaconInbox(Duration expiration) {
        this.expirationNanos = expiration.toNanos();
    }

    /** Files what the radio received. */
    void add(List<Datagram> received) {
        for (Datagram d : received) {
            Optional<Beacon> beacon = BeaconCodec.decode(d.payload());
            if (beacon.isEmpty()) {
                malformed++;
                continue;
            }
            Beacon b = beacon.get();
            TimedBeacon old = newest.get((int) b.droneId());
            if (old == null || b.sequence() > old.beacon().sequence()
                    || d.receivedNanos() - old.atNanos() > expirationNanos) {
                newest.put((int) b.droneId(), new TimedBeacon(b, d.receivedNanos()));
            }
        }
    }

    /** The newest unexpired beacon of every other drone, by sender id, with the time it arrived. */
    Map<Integer, TimedBeacon> receivedFor(long nowNanos) {
        for (Iterator<TimedBeacon> it = newest.values().iterator(); it.hasNext(); ) {
            if (nowNanos - it.next().atNanos() > expirationNanos) {
                it.remove();
            }
        }
        return new LinkedHashMap<>(newest);
    }

    long malformed() {
        return malformed;
    }
}
