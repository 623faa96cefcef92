package org.collisionsim.protocol.dtn;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.InputException;
import org.collisionsim.api.Protocol;
import org.collisionsim.api.ProtocolFactory;
import org.collisionsim.testkit.FakeDrone;
import org.collisionsim.testkit.Swarm;

/**
 * A test kit swarm of DTN drones on a line (east of one home, 10 m up), with the messages made by the test: the
 * generator is kept silent ({@link #QUIET}) unless a test says otherwise.
 */
final class DtnSwarm {

    static final GeoPoint HOME = new GeoPoint(39.48, -0.34, 0);
    /** No message of the generator's: the first one would come after a day, and the traffic stops after 1 ms. */
    static final String QUIET = "dtn.arrivals = fixed\ndtn.messageIntervalS = 86400\ndtn.trafficStopS = 0.001\n";

    final Swarm swarm;

    private DtnSwarm(Swarm swarm) {
        this.swarm = swarm;
    }

    static Protocol configure(ProtocolFactory factory, Path dir, String properties) throws IOException, InputException {
        Path file = Files.createTempFile(dir, "dtn", ".properties");
        Files.writeString(file, properties);
        return factory.configure(file);
    }

    /** Drones at these distances east of home (m), within {@code rangeM} of each other, the test started. */
    static DtnSwarm of(Protocol protocol, double rangeM, Path results, double... eastM) {
        List<GeoPoint> at = new ArrayList<>();
        for (double e : eastM) {
            at.add(point(e));
        }
        DtnSwarm s = new DtnSwarm(new Swarm(protocol, at, rangeM));
        for (int id = 1; id <= eastM.length; id++) {
            s.swarm.drone(id).setResultsDir(results);
        }
        s.swarm.start();
        s.swarm.startTest();
        return s;
    }

    static GeoPoint point(double eastM) {
        return FakeDrone.offset(HOME, eastM, 0, 10);
    }

    void moveTo(int id, double eastM) {
        swarm.drone(id).placeAt(point(eastM), 10, 90, "AUTO");
    }

    DtnNode node(int id) {
        return ((DtnDrone) swarm.protocolOn(id)).node();
    }

    /** Drone {@code from} makes a message for {@code to} now. */
    Message create(int from, int to) {
        return node(from).create(swarm.clock().nowNanos(), to);
    }

    void advanceS(double s) {
        swarm.advance(Duration.ofMillis(Math.round(s * 1000)));
    }

    /** The messages drone {@code id} put on the air, in order, as read back. */
    List<Wire.Data> dataSent(int id) {
        return swarm.radio(id).sent().stream().map(Wire::read).filter(f -> f instanceof Wire.Data)
                .map(f -> (Wire.Data) f).toList();
    }
}
