package org.collisionsim.protocol.dtn;

import org.collisionsim.api.ParameterValues;

/** Binary spray and wait (Spyropoulos, Psounis and Raghavendra, 2005): {@code --protocol spray-and-wait}. */
public final class SprayAndWaitFactory extends DtnPlugin {

    public static final String NAME = "spray-and-wait";

    public SprayAndWaitFactory() {
        super(NAME, "DTN binary spray and wait (Spyropoulos et al. 2005): L copies, halved at each encounter, "
                + "then direct delivery", DtnSettings.with(DtnSettings.SPRAY_COPIES));
    }

    @Override
    Router router(ParameterValues values) {
        return Router.sprayAndWait((int) values.integer(DtnSettings.COPIES));
    }
}
