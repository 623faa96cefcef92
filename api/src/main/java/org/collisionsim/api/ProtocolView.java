package org.collisionsim.api;

import java.util.List;

/**
 * What a protocol shows of one drone at one instant: its state by name (the desktop colours drones by it) and what
 * to draw. Immutable: built on the engine's threads, read on the event thread.
 *
 * @param state      the protocol state's name ("NORMAL", ...); {@link #NONE}'s is empty
 * @param avoidingId the drone it is dealing with, or -1
 * @param overlays   what to draw for this drone
 */
public record ProtocolView(String state, int avoidingId, List<Overlay> overlays) {

    /** A drone without a protocol, or one the protocol has not started on. */
    public static final ProtocolView NONE = new ProtocolView("", -1, List.of());

    public ProtocolView {
        overlays = List.copyOf(overlays);
    }
}
