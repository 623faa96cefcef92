package org.collisionsim.vehicle;

import java.net.InetSocketAddress;

/** Where a vehicle speaks MAVLink. */
public sealed interface MavEndpoint {

    InetSocketAddress address();

    /**
     * The vehicle sends datagrams from this address to the controller's UDP address (as MAVProxy's
     * {@code --out} does); the controller tells drones apart by this source address.
     */
    record Udp(InetSocketAddress address) implements MavEndpoint {

        /**
         * The sender is not known in advance (MAVProxy's {@code --out} in a VM or beside SITL, from a port of its
         * choosing): the first datagram from an unknown sender whose MAVLink system id is the drone id is it.
         */
        public static final InetSocketAddress ANY_SENDER = new InetSocketAddress(0);
    }

    /** The vehicle listens on this TCP address (SITL's 5760 + 10·n); the controller connects to it. */
    record Tcp(InetSocketAddress address) implements MavEndpoint {
    }

    /** The vehicle is reached through an in-memory link on virtual time (no socket, no address). */
    record Memory(MemoryLink link) implements MavEndpoint {

        @Override
        public InetSocketAddress address() {
            return null;
        }
    }
}
