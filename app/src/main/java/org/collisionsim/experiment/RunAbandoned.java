package org.collisionsim.experiment;

import java.io.IOException;

/**
 * A run given up: a plug-in's callback was caught blocked or looping and did not return when interrupted, so the
 * run's loop cannot go on and nothing it computed can be trusted. Its vehicles are stopped and no results are
 * written; the message names the plug-in, the drone and the callback.
 */
public final class RunAbandoned extends IOException {

    RunAbandoned(String message) {
        super(message);
    }
}
