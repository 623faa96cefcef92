package org.collisionsim.protocol.dtn;

import org.collisionsim.api.ParameterValues;

/**
 * The DTN plug-in with its router as a parameter ({@code dtn.router}: {@code epidemic}, the default, or
 * {@code spray-and-wait}): {@code --protocol dtn}, for a battery or the desktop that picks the router in the
 * protocol's file. {@code epidemic} and {@code spray-and-wait} are the same with the router fixed.
 */
public final class DtnFactory extends DtnPlugin {

    public static final String NAME = "dtn";

    public DtnFactory() {
        super(NAME, "DTN routing, epidemic or spray and wait (dtn.router), between drones that meet: "
                + "buffers, TTLs, summary vectors", DtnSettings.with(DtnSettings.ROUTER_CHOICE, DtnSettings.SPRAY_COPIES));
    }

    @Override
    Router router(ParameterValues values) {
        return values.text(DtnSettings.ROUTER).equals(Router.EPIDEMIC.name()) ? Router.EPIDEMIC
                : Router.sprayAndWait((int) values.integer(DtnSettings.COPIES));
    }
}
