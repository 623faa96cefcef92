package org.collisionsim.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.collisionsim.api.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The battery window's form on the desktop's vagrant configuration: the fleet, one run at a time. */
class BatteryCheckTest {

    @TempDir
    Path temp;

    private final BatteryCheck check = new BatteryCheck(new SettingsCheck(Map.of()), Map.of(), Path.of("config"));

    @Test
    void aFleetFliesTheBatteryOneRunAtATimeWithTheConfigurationsAddress() throws Exception {
        BatteryCheck.Checked c = check.check(form(fleet(2), "4"));

        assertThat(c.jobs()).isEqualTo(1);
        assertThat(c.options().backend()).isEqualTo("vagrant");
        assertThat(c.options().vehicles().vagrant().vmDir()).isEqualTo(temp.resolve("fleet"));
        assertThat(c.options().vehicles().controllerUdp().getPort()).isZero();
    }

    @Test
    void aFleetSmallerThanTheLargestScenarioIsOneLine() throws Exception {
        Path fleet = fleet(1);
        assertThatThrownBy(() -> check.check(form(fleet, "1"))).isInstanceOf(InputException.class)
                .hasMessage(fleet + ": --vm-dir: holds 1 drone VM(s) (folders 1..1), the scenario flies 2");
    }

    private Path fleet(int vms) throws Exception {
        Path fleet = temp.resolve("fleet");
        for (int n = 1; n <= vms; n++) {
            Files.writeString(Files.createDirectories(fleet.resolve(Integer.toString(n))).resolve("Vagrantfile"),
                    "Vagrant.configure(\"2\") { }\n");
        }
        return fleet;
    }

    private static BatteryCheck.Form form(Path fleet, String jobs) {
        DesktopSettings d = DesktopSettings.defaults();
        DesktopSettings vms = new DesktopSettings("vagrant", d.sitlBinary(), fleet.toString(), d.scenarioFolder(),
                d.missionFiles(), d.speedsFile(), d.drones(), d.host(), d.port(), d.refreshMs(), d.minRedrawPx(),
                d.protocolOn(), d.link(), d.fixedRangeM(), d.minAltitudeM(), d.speedup(), d.seed(), d.tileUrl(),
                d.protocol(), d.automatic(), d.protocolName());
        return new BatteryCheck.Form("missions/thesis", "1", "1", jobs, "1", d.linkOption(), d.minAltitudeM(), vms,
                d.protocol());
    }
}
