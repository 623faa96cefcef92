package org.collisionsim.experiment;

import java.io.IOException;
import java.util.function.Supplier;
import org.collisionsim.avoidance.BeaconExchange;
import org.collisionsim.api.UtmPoint;
import org.collisionsim.link.ChannelReport;
import org.collisionsim.link.LinkModel;
import org.collisionsim.api.Radio;

/**
 * Where the drones' radios meet: in memory ({@link MemoryMedium}), the link model applied per sender →
 * receiver. The plug-ins see only their {@link Radio}.
 */
interface RadioMedium {

    /** A drone's radio on this medium. */
    interface DroneRadio extends Radio, AutoCloseable {

        /** Datagrams it put on the air. */
        long sent();

        /** Nothing more on the air. */
        @Override
        void close();
    }

    /** Drone {@code droneId}'s radio; {@code position} is where the drone is now, null before its first fix. */
    DroneRadio open(int droneId, Supplier<UtmPoint> position) throws IOException;

    LinkModel link();

    /** What the link model decided so far. */
    BeaconExchange.Stats stats();

    /** What the radio did: per drone, by distance, latency and airtime, whatever the link model. */
    ChannelReport channelReport();
}
