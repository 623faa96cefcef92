package org.collisionsim.mission;

import org.collisionsim.api.InputException;
import org.collisionsim.api.TextFiles;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The rules SPEC §4 sets for QGroundControl missions, shared by the {@code .waypoints} and {@code .plan}
 * readers. Home is never an item here: the readers leave it out.
 * <ul>
 * <li>The mission starts at the first item marked current, else at the first item; if that item has no
 *     position, at the next one that has. Items before the start are dropped: the simulator takes off by
 *     itself (so a leading TAKEOFF is redundant) and sets the speed from the speeds file when the test starts
 *     (so a leading DO_CHANGE_SPEED would be overridden anyway).</li>
 * <li>Positional items below the minimum flight altitude are raised to it; other items pass through
 *     unchanged (DO_CHANGE_SPEED, RTL, LAND here, ...).</li>
 * </ul>
 */
final class QgcMissionRules {

    /** An item as read, with the 1-based line it came from. */
    record Item(int line, boolean current, MissionItem item) {
    }

    private QgcMissionRules() {
    }

    static Mission mission(Path file, String name, List<Item> items, double minAltitudeM) throws InputException {
        InputFiles.checkItemCount(file, 0, items.size());
        for (Item it : items) {
            if (it.item().isPositional()) {
                InputFiles.checkLatLon(file, it.line(), it.item().latDeg(), it.item().lonDeg());
            }
        }
        int from = 0;
        Item current = null;
        for (int i = 0; i < items.size(); i++) {
            if (items.get(i).current()) {
                current = items.get(i);
                from = i;
                break;
            }
        }
        while (from < items.size() && !items.get(from).item().isPositional()) {
            from++;
        }
        if (from == items.size()) {
            if (current != null) {
                throw new InputException(file, current.line(),
                        "no waypoint with a position at or after the item marked current");
            }
            throw new InputException(file, "no waypoint with a position: nothing to fly (empty mission)");
        }
        List<MissionItem> out = new ArrayList<>();
        for (Item it : items.subList(from, items.size())) {
            MissionItem m = it.item();
            out.add(m.isPositional() && m.altM() < minAltitudeM ? m.withAltM(minAltitudeM) : m);
        }
        return new Mission(name, file, out);
    }
}
