package org.collisionsim.clock;

import java.util.Locale;

/** How a run's time passes. */
public enum ClockMode {
    /** One discrete-event schedule, as fast as the CPU allows, the same on every machine ({@link VirtualTime}). */
    VIRTUAL,
    /** Wall time times the speed-up: for watching, and for vehicles that keep their own time (SITL, VMs). */
    SCALED;

    /** The name on the command line and in the results. */
    public String label() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** The mode of a {@link #label()} (as plan.json keeps it). */
    public static ClockMode ofLabel(String label) {
        return valueOf(label.toUpperCase(Locale.ROOT));
    }
}
