package org.collisionsim.protocol.dtn;

import java.util.ArrayList;
import java.util.List;
import org.collisionsim.api.Parameter;
import org.collisionsim.api.ParameterValues;

/**
 * The DTN plug-ins' parameters, checked by the API's loader, and their values for a run. The defaults, and why,
 * are in docs/protocols.md.
 */
record DtnSettings(long helloPeriodNanos, long tickNanos, double messageIntervalS, Traffic.Arrivals arrivals,
                   int messageBytes, long ttlNanos, double trafficStopS, int bufferMessages, DropPolicy dropPolicy,
                   boolean immunity, int messagesPerTick) {

    static final String ROUTER = "dtn.router";
    static final String COPIES = "spray.copies";

    /** Every router's parameters. */
    static final List<Parameter> COMMON = List.of(
            Parameter.number("dtn.helloPeriodMs", Parameter.Type.MILLIS, "ms", "1000", 100, 60_000,
                    "Time between two hellos (the digest of the drone's summary vector) of a drone"),
            Parameter.number("dtn.tickMs", Parameter.Type.MILLIS, "ms", "100", 10, 10_000,
                    "Time between two looks at the radio, each answering what arrived"),
            Parameter.number("dtn.messageIntervalS", Parameter.Type.DECIMAL, "s", "10", 0.1, 86_400,
                    "Mean time between two messages a drone makes"),
            Parameter.choice("dtn.arrivals", "exponential", List.of("exponential", "fixed"),
                    "Time between two messages: exponential (Poisson traffic) or fixed"),
            Parameter.number("dtn.messageBytes", Parameter.Type.INTEGER, "B", "1000", 0, Wire.MAX_BODY_BYTES,
                    "Size of a message's body (one datagram with its 24-byte header)"),
            Parameter.number("dtn.ttlS", Parameter.Type.DECIMAL, "s", "300", 1, 86_400,
                    "A message's lifetime from its making: dropped everywhere after it"),
            Parameter.number("dtn.trafficStopS", Parameter.Type.DECIMAL, "s", "0", 0, 86_400,
                    "No message is made this long after the test's start (0: made until the drone lands)"),
            Parameter.number("dtn.bufferMessages", Parameter.Type.INTEGER, "", "100", 1, 20_000,
                    "Messages a drone's buffer holds, its own included"),
            Parameter.choice("dtn.dropPolicy", "oldest", List.of("oldest", "fifo", "tail"),
                    "Full buffer: drop the message made first (oldest), held longest (fifo), or the newcomer (tail)"),
            Parameter.flag("dtn.immunity", false,
                    "Spread the ids of delivered messages with the summary vectors, and drop their copies"),
            Parameter.number("dtn.messagesPerTick", Parameter.Type.INTEGER, "", "20", 1, 1000,
                    "Messages a drone sends at most per tick, over all its neighbours"));

    static final Parameter SPRAY_COPIES = Parameter.number(COPIES, Parameter.Type.INTEGER, "", "4", 1, 65_535,
            "Copies of a message in the network (L), its source's at first");

    static final Parameter ROUTER_CHOICE = Parameter.choice(ROUTER, "epidemic", List.of("epidemic", "spray-and-wait"),
            "The router: epidemic (Vahdat and Becker) or binary spray and wait (Spyropoulos et al.)");

    static List<Parameter> with(Parameter... more) {
        List<Parameter> all = new ArrayList<>(List.of(more));
        all.addAll(COMMON);
        return List.copyOf(all);
    }

    static DtnSettings of(ParameterValues v) {
        return new DtnSettings(v.millis("dtn.helloPeriodMs").toNanos(), v.millis("dtn.tickMs").toNanos(),
                v.decimal("dtn.messageIntervalS"), Traffic.Arrivals.of(v.text("dtn.arrivals")),
                (int) v.integer("dtn.messageBytes"), Math.round(v.decimal("dtn.ttlS") * 1e9),
                v.decimal("dtn.trafficStopS"), (int) v.integer("dtn.bufferMessages"),
                DropPolicy.of(v.text("dtn.dropPolicy")), v.flag("dtn.immunity"), (int) v.integer("dtn.messagesPerTick"));
    }

    /**
     * A neighbour not heard for two and a half hello periods is out of range: one lost hello does not end a contact,
     * and a drone that left is sent to for at most that long.
     */
    long neighbourTimeoutNanos() {
        return helloPeriodNanos * 5 / 2;
    }
}
