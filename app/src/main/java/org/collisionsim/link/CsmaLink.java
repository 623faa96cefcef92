package org.collisionsim.link;


/**
 * {@code --link csma[:logdistance]}: the in-JVM 802.11a carrier-sense channel ({@link CarrierSense}) at the
 * 6 Mbit/s broadcast rate, with the thesis' loss curve or log-distance path loss.
 */
public record CsmaLink(Propagation propagation) implements SharedChannel {

    @Override
    public Channel open(int nodes, long seed) {
        return new CarrierSense(nodes, propagation, rateMbps(), seed);
    }

    @Override
    public String spec() {
        return propagation.name().isEmpty() ? "csma" : "csma:" + propagation.name();
    }
}
