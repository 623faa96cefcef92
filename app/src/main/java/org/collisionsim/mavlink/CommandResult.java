package org.collisionsim.mavlink;

/** How a command to a drone ended; translated from COMMAND_ACK / MISSION_ACK in one place. */
public enum CommandResult {
    OK, DENIED, UNSUPPORTED, FAILED, TIMEOUT, LINK_LOST;

    public boolean ok() {
        return this == OK;
    }
}
