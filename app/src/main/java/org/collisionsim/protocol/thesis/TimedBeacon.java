package org.collisionsim.protocol.thesis;

/**
 * A beacon with the instant it was sent (own beacon) or received (a neighbour's: the medium delivers it at the
 * simulated instant it was sent, so receive time is send time).
 *
 * @param beacon  the beacon
 * @param atNanos simulated nanoseconds when it was sent or received
 */
public record TimedBeacon(Beacon beacon, long atNanos) {

    public TimedBeacon {
        if (beacon == null) {
            throw new IllegalArgumentException("beacon is null");
        }
    }

    /** The instant of the position fix the points were computed from: point k is at fixNanos + k·hop. */
    public long fixNanos() {
        return atNanos - beacon.ageNanos();
    }
}
