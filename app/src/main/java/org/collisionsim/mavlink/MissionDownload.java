package org.collisionsim.mavlink;

import java.util.List;
import org.collisionsim.mission.MissionItem;

/** A mission read back from a drone: the result and, when OK, every item including seq 0 (home). */
public record MissionDownload(CommandResult result, List<MissionItem> items) {

    public MissionDownload {
        items = List.copyOf(items);
    }
}
