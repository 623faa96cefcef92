package org.collisionsim.protocol.dtn;

import org.collisionsim.api.ParameterValues;

/** Epidemic routing with summary-vector anti-entropy (Vahdat and Becker, 2000): {@code --protocol epidemic}. */
public final class EpidemicFactory extends DtnPlugin {

    public static final String NAME = "epidemic";

    public EpidemicFactory() {
        super(NAME, "DTN epidemic routing (Vahdat and Becker 2000): summary vectors, buffers, TTLs, "
                + "messages between random drones", DtnSettings.with());
    }

    @Override
    Router router(ParameterValues values) {
        return Router.EPIDEMIC;
    }
}
