package org.collisionsim.protocol.thesis;

import org.collisionsim.api.UtmPoint;

/** The orders the collision detector gives its drone (thesis figure 21 rectangles). */
public interface AvoidanceActions {

    /** Hold position now (take control, LOITER). */
    void stop();

    /** Go to the safe point (guided go-to). */
    void moveTo(UtmPoint safePoint);

    /** Continue the mission (AUTO). */
    void resume();

    /** Emergency landing where the drone is. */
    void land();
}
