package org.collisionsim.link;

/**
 * A frame a node received from a {@link Channel}.
 *
 * @param atNanos    when its last bit arrived
 * @param powerDbm   received signal power (NaN when the model has none: the thesis' loss formula)
 * @param snrDb      signal to noise and interference (NaN when the model has none)
 */
public record Reception(int receiver, long frameId, long atNanos, double powerDbm, double snrDb) {
}
