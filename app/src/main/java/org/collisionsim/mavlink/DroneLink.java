package org.collisionsim.mavlink;

/** What an {@link Order} may use of its drone: send a message, address it, read the simulated time. */
interface DroneLink {

    void send(Object payload);

    int targetSystem();

    int targetComponent();

    long nanos();

    /** Whether the drone asked for mission items with MISSION_REQUEST_INT (ArduPilot 4.x) last time. */
    boolean missionIntPreferred();

    void missionIntPreferred(boolean preferred);

    /** Whether a mode change goes straight to SET_MODE: this drone answered DO_SET_MODE UNSUPPORTED before. */
    boolean setModeMessagePreferred();

    void setModeMessagePreferred(boolean preferred);
}
