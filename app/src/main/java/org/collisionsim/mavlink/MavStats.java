package org.collisionsim.mavlink;

/** Frame counters of the controller: decoded frames received, frames sent, frames dropped (bad, unknown, unroutable). */
public record MavStats(long received, long sent, long dropped) {
}
