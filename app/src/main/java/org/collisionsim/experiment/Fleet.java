package org.collisionsim.experiment;

import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.stream.Stream;
import org.collisionsim.mavlink.Drone;

/**
 * The run's drones, in id order (ids 1..N): each a {@link DroneNode} that owns its vehicle, its MAVLink drone
 * (connection, telemetry, actions, mission transfer) and, once the protocol starts, its protocol context and radio.
 */
final class Fleet implements Iterable<DroneNode> {

    private final List<DroneNode> nodes = new ArrayList<>();

    /** The next drone: its id must be the next one. */
    void add(DroneNode node) {
        if (node.id != nodes.size() + 1) {
            throw new IllegalArgumentException("drone " + node.id + " added as drone " + (nodes.size() + 1));
        }
        nodes.add(node);
    }

    /** Drone {@code id}, or null if the run has no such drone (yet). */
    DroneNode get(int id) {
        return id >= 1 && id <= nodes.size() ? nodes.get(id - 1) : null;
    }

    int size() {
        return nodes.size();
    }

    List<Drone> drones() {
        return nodes.stream().map(n -> n.drone).toList();
    }

    Stream<DroneNode> stream() {
        return nodes.stream();
    }

    @Override
    public Iterator<DroneNode> iterator() {
        return nodes.iterator();
    }
}
