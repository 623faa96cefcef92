package org.collisionsim.link;


/**
 * {@code --link csma[:logdistance]}: the in-JVM 802.11a carrier-sense channel ({@link CarrierSense}) at the
 * 6 Mbit/s broadcast rate, with the thesis' loss curve or log-distance path loss.
 */
public record CsmaLink(Propagation propagation) implements SharedChannel {

    /** Broadcast frames go at the basic rate: no acknowledgement tells the sender a faster one works. */
    public static final int RATE_MBPS = 6;

    @Override
    public Channel open(int nodes, long seed) {
        return new CarrierSense(nodes, propagation, RATE_MBPS, seed);
    }

    @Override
    public String spec() {
        return propagation.name().isEmpty() ? "csma" : "csma:" + propagation.name();
    }
}
