package org.collisionsim.gui;

import java.awt.Color;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/** A drone's colour by its protocol state (the map, the legend, the replay and the plots' shading). */
final class StateColours {

    static final Map<String, Color> LEGEND = legend();

    private StateColours() {
    }

    static Color of(String state) {
        Color c = LEGEND.get(state);
        return c != null ? c : new Color(0x607D8B);
    }

    private static Map<String, Color> legend() {
        Map<String, Color> m = new LinkedHashMap<>();
        m.put("NORMAL", new Color(0x43A047));
        m.put("STAND_STILL", new Color(0xFB8C00));
        m.put("MOVING_ASIDE", new Color(0xFDD835));
        m.put("GO_ON_PLEASE", new Color(0x1E88E5));
        m.put("PASSING_BY", new Color(0x8E24AA));
        m.put("EMERGENCY_LAND", new Color(0xE53935));
        return Collections.unmodifiableMap(m);
    }
}
