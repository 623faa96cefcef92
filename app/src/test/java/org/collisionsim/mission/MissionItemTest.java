package org.collisionsim.mission;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class MissionItemTest {

    private static MissionItem item(int command, double lat, double lon) {
        return new MissionItem(command, MissionItem.FRAME_GLOBAL_RELATIVE_ALT, 0, 0, 0, 0, lat, lon, 20, true);
    }

    @Test
    void navigationCommandsWithAPositionArePathPoints() {
        assertThat(item(MissionItem.CMD_NAV_WAYPOINT, 39.48, -0.35).isPositional()).isTrue();
        assertThat(item(MissionItem.CMD_NAV_TAKEOFF, 39.48, -0.35).isPositional()).isTrue();
        assertThat(item(MissionItem.CMD_NAV_LOITER_TIME, 0, -0.35).isPositional()).isTrue();
        assertThat(item(MissionItem.CMD_NAV_LAND, 39.48, 0).isPositional()).isTrue();
    }

    @Test
    void zeroZeroMeansHereAndCommandsHaveNoPosition() {
        assertThat(item(MissionItem.CMD_NAV_TAKEOFF, 0, 0).isPositional()).isFalse();
        assertThat(item(MissionItem.CMD_NAV_WAYPOINT, 0, 0).isPositional()).isFalse();
        assertThat(MissionItem.landHere().isPositional()).isFalse();
        assertThat(item(MissionItem.CMD_DO_CHANGE_SPEED, 39.48, -0.35).isPositional()).isFalse();
        assertThat(item(MissionItem.CMD_NAV_RETURN_TO_LAUNCH, 39.48, -0.35).isPositional()).isFalse();
    }
}
