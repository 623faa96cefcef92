package org.collisionsim.experiment;

/** The experiment lifecycle of SPEC §3, in order. */
public enum Phase {
    CONFIGURING("configuring"),
    STARTING("starting vehicles"),
    READY_TO_FLY("ready to fly"),
    TAKING_OFF("take-off in progress"),
    READY_TO_BEGIN("ready to begin test"),
    TEST_IN_PROGRESS("test in progress"),
    TEST_FINISHED("test finished"),
    SHUTTING_DOWN("shutting down");

    private final String label;

    Phase(String label) {
        this.label = label;
    }

    public String label() {
        return label;
    }
}
