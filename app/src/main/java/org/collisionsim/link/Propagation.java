package org.collisionsim.link;

import java.util.random.RandomGenerator;

/**
 * How far a frame carries in the carrier-sense model: the range within which it is sensed (defers others,
 * interferes with other frames) and whether a receiver decodes it when it is alone on the channel.
 */
public sealed interface Propagation permits ThesisLoss, LogDistanceLoss {

    /** Beyond this distance a frame is neither sensed nor decoded. */
    double senseRangeM();

    /** Whether a frame alone on the channel is decoded {@code distanceM} away. */
    boolean decoded(double distanceM, RandomGenerator rng);

    /** Received power {@code distanceM} away; NaN for a model without powers. */
    double powerDbm(double distanceM);

    /** Signal to noise of a frame alone; NaN for a model without powers. */
    double snrDb(double distanceM);

    /** The suffix of {@code --link csma[:NAME]}, empty for the default. */
    String name();
}
