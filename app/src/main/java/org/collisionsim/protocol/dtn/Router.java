package org.collisionsim.protocol.dtn;

/**
 * What a router hands to a neighbour that lacks a message, once the summary vectors told the two apart (the
 * exchange itself, {@link DtnNode}, is the same for both routers).
 */
interface Router {

    /** Send the message with {@code give} copies; the sender keeps {@code keep}. */
    record Handover(int give, int keep) {
    }

    String name();

    /** The copies a message starts with at its source. */
    int initialCopies();

    /** What to do with {@code c} for neighbour {@code neighbourId}, who lacks it: a handover, or null to keep it. */
    Handover plan(MessageStore.Copy c, int neighbourId);

    /**
     * Epidemic routing (Vahdat and Becker, 2000): every message to every neighbour that lacks it. Copies are not
     * counted (0).
     */
    Router EPIDEMIC = new Router() {
        private final Handover all = new Handover(0, 0);

        @Override
        public String name() {
            return "epidemic";
        }

        @Override
        public int initialCopies() {
            return 0;
        }

        @Override
        public Handover plan(MessageStore.Copy c, int neighbourId) {
            return all;
        }
    };

    /**
     * Binary spray and wait (Spyropoulos, Psounis and Raghavendra, "Spray and Wait: An Efficient Routing Scheme for
     * Intermittently Connected Mobile Networks", WDTN 2005, §3): the source starts with L copies; a drone holding
     * n &gt; 1 gives ⌊n/2⌋ to a neighbour without the message and keeps ⌈n/2⌉ (spray); with one left it only hands
     * the message to its destination (wait). The copies are given up when the datagram goes on the air, not when it
     * arrives: a lost handover loses its copies, so the network never holds more than L, at the cost of fewer when
     * the link loses frames.
     */
    static Router sprayAndWait(int copies) {
        if (copies < 1) {
            throw new IllegalArgumentException("spray and wait needs at least one copy: " + copies);
        }
        return new Router() {
            @Override
            public String name() {
                return "spray-and-wait";
            }

            @Override
            public int initialCopies() {
                return copies;
            }

            @Override
            public Handover plan(MessageStore.Copy c, int neighbourId) {
                if (neighbourId == c.message.destination()) {
                    return new Handover(1, c.copies); // delivery: nothing of the budget is spent on it
                }
                if (c.copies > 1) {
                    int give = c.copies / 2;
                    return new Handover(give, c.copies - give);
                }
                return null;
            }
        };
    }
}
