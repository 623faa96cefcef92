package org.collisionsim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.SwingUtilities;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.finder.WindowFinder;
import org.assertj.swing.fixture.DialogFixture;
import org.assertj.swing.timing.Timeout;
import org.collisionsim.cli.PluginJars;
import org.collisionsim.experiment.RunSpec;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * The configuration and protocol dialogs on their own: the drone count follows the scenario filled in, the Vagrant
 * VM folder and the controller's address are checked as the command line checks them and reach the run, and any
 * plug-in the engine finds (a jar in the protocols folder included) can be picked, with its own parameters.
 */
@ResourceLock(GuiHarness.SCREEN)
class ConfigDialogTest {

    private static final Timeout DIALOG = Timeout.timeout(20, TimeUnit.SECONDS);
    private static final String THREE = "missions/multi/3-head-on-and-crossing";
    private static final String TWO = "missions/thesis/2-head-on";

    /** A plug-in of a researcher's own: one parameter, no radio. */
    private static final String QUIET = """
            package lab;

            import java.nio.file.Path;
            import java.util.List;
            import java.util.Map;
            import org.collisionsim.api.InputException;
            import org.collisionsim.api.*;

            public final class Quiet implements ProtocolFactory {
                static final List<Parameter> PARAMETERS = List.of(Parameter.number("quiet.holdMs",
                        Parameter.Type.MILLIS, "ms", "1500", 100, 60000, "How long it keeps quiet"));

                public String name() { return "quiet"; }
                public String description() { return "Keeps quiet"; }
                public List<Parameter> parameters() { return PARAMETERS; }

                public Protocol configure(Path file) throws InputException {
                    ParameterValues v = Parameters.load(file, PARAMETERS);
                    return new Protocol() {
                        public String name() { return "quiet"; }
                        public Map<String, String> parameters() { return v.asMap(); }
                        public boolean usesRadio() { return false; }
                        public DroneProtocol create(DroneContext drone) {
                            return new DroneProtocol() {
                                public DroneStats stats(long untilNanos) { return DroneStats.NONE; }
                            };
                        }
                    };
                }
            }
            """;

    @BeforeAll
    static void display() {
        GuiHarness.assumeDisplay();
    }

    @TempDir
    Path temp;

    @Test
    void theDroneCountFollowsTheScenarioFilledIn() throws Exception {
        try (GuiHarness h = new GuiHarness(temp)) {
            Robot robot = h.robot();
            // remembered from a run of 2-head-on with its 2 drones
            h.prefs.put("scenarioFolder", TWO);
            h.prefs.put("drones", "2");
            h.prefs.put("tileUrl", "");
            new Desktop(h.context).launch(Path.of(THREE));

            DialogFixture config = WindowFinder.findDialog("config").withTimeout(60, TimeUnit.SECONDS).using(robot);
            config.button("ok").requireEnabled(DIALOG);
            config.comboBox("drones").requireSelection("3");
            assertThat(config.comboBox("drones").contents()).containsExactly("1", "2", "3");

            config.comboBox("drones").selectItem("1");
            config.textBox("speedup").deleteText().enterText("12");
            config.button("ok").requireEnabled(DIALOG);
            config.comboBox("drones").requireSelection("1"); // another value of the same scenario keeps it

            config.textBox("scenarioFolder").deleteText().enterText(TWO);
            awaitContents(config, "1", "2");
            config.button("ok").requireEnabled(DIALOG);
            config.comboBox("drones").requireSelection("2");

            config.textBox("scenarioFolder").deleteText().enterText(THREE);
            awaitContents(config, "1", "2", "3");
            config.button("ok").requireEnabled(DIALOG);
            config.comboBox("drones").requireSelection("3");
            ConfigDialog dialog = (ConfigDialog) config.target();
            assertThat(GuiActionRunner.execute(() -> dialog.checkedNow().drones())).isEqualTo(3);
            assertThat(GuiActionRunner.execute(() -> dialog.settings().drones())).isEqualTo("3");
            config.button("cancel").click();
            assertThat(h.exited.await(20, TimeUnit.SECONDS)).isTrue();
        }
    }

    @Test
    void theVagrantFolderAndTheControllersAddressAreCheckedAsOnTheCommandLineAndReachTheRun() throws Exception {
        try (GuiHarness h = new GuiHarness(temp)) {
            Robot robot = h.robot();
            Path fleet = Files.createDirectories(temp.resolve("fleet"));
            Path file = Files.writeString(temp.resolve("not-a-folder"), "x");
            AtomicReference<Optional<ConfigDialog.Result>> answer = open(DesktopSettings.defaults(),
                    new SettingsCheck(Map.of()));
            DialogFixture config = WindowFinder.findDialog("config").withTimeout(60, TimeUnit.SECONDS).using(robot);
            config.button("ok").requireEnabled(DIALOG);
            config.textBox("vmFolder").requireDisabled();

            config.radioButton("backend.vagrant").click();
            config.textBox("vmFolder").requireEnabled();
            GuiHarness.awaitText(config.label("message"), "--backend vagrant: give the folder of drone VMs with --vm-dir DIR");
            config.button("ok").requireDisabled();
            config.textBox("vmFolder").enterText(temp.resolve("missing").toString());
            GuiHarness.awaitText(config.label("message"), temp.resolve("missing") + ": --vm-dir: not a folder");
            config.textBox("vmFolder").deleteText().enterText(file.toString());
            GuiHarness.awaitText(config.label("message"), file + ": --vm-dir: not a folder");
            config.button("ok").requireDisabled();
            config.textBox("vmFolder").deleteText().enterText(fleet.toString());
            config.button("ok").requireEnabled(DIALOG);

            config.textBox("host").deleteText().enterText("localhost");
            GuiHarness.awaitText(config.label("message"), "--host-ip: expected an IP address, got 'localhost'");
            config.button("ok").requireDisabled();
            config.textBox("host").deleteText().enterText("127.0.0.1");
            config.textBox("port").deleteText().enterText("70000");
            GuiHarness.awaitText(config.label("message"), "--port: must be 0..65535, got 70000");
            config.textBox("port").deleteText().enterText("14550");
            config.button("ok").requireEnabled(DIALOG);
            GuiHarness.closeWith(config, "ok");

            GuiHarness.await("the dialog's answer", Duration.ofSeconds(20), () -> answer.get() != null);
            ConfigDialog.Result r = answer.get().orElseThrow();
            assertThat(r.settings().backend()).isEqualTo("vagrant");
            assertThat(r.settings().vmFolder()).isEqualTo(fleet.toString());
            SettingsCheck.Checked checked = r.checked();
            RunSpec spec = checked.spec(checked.protocol(), Path.of("config"), Files.createDirectories(
                    temp.resolve("run")));
            assertThat(spec.backend()).isEqualTo("vagrant");
            assertThat(spec.vehicles().vagrant().vmDir()).isEqualTo(fleet);
            assertThat(spec.vehicles().vagrant().knownHosts()).isEqualTo(fleet.resolve("known_hosts"));
            assertThat(spec.vehicles().controllerUdp()).isEqualTo(new InetSocketAddress("127.0.0.1", 14550));
        }
    }

    @Test
    void anyPluginTheEngineFindsCanBeChosenWithItsOwnParameters() throws Exception {
        try (GuiHarness h = new GuiHarness(temp)) {
            Robot robot = h.robot();
            Path protocols = Files.createDirectories(temp.resolve("protocols"));
            Path jar = PluginJars.build(temp.resolve("build"), "lab", "Quiet", QUIET);
            Files.move(jar, protocols.resolve("quiet.jar"));
            SettingsCheck checker = new SettingsCheck(Map.of(), protocols);
            AtomicReference<Optional<ConfigDialog.Result>> answer = open(DesktopSettings.defaults(), checker);
            DialogFixture config = WindowFinder.findDialog("config").withTimeout(60, TimeUnit.SECONDS).using(robot);
            config.button("ok").requireEnabled(DIALOG);
            // what `collisionsim protocols` lists, the jar's included; "none" is the protocol switched off
            awaitContents(config.comboBox("protocolName").target(), "dtn", "mbcap", "quiet", "thesis");
            config.comboBox("protocolName").requireSelection("thesis");
            config.comboBox("protocolName").selectItem("quiet");
            config.button("ok").requireEnabled(DIALOG);
            GuiHarness.closeWith(config, "ok");
            GuiHarness.await("the dialog's answer", Duration.ofSeconds(20), () -> answer.get() != null);
            ConfigDialog.Result r = answer.get().orElseThrow();
            assertThat(r.settings().protocolName()).isEqualTo("quiet");
            SettingsCheck.ProtocolChoice quiet = r.checked().protocol();
            assertThat(quiet.name()).isEqualTo("quiet");

            AtomicReference<Optional<ProtocolDialog.Result>> values = new AtomicReference<>();
            SwingUtilities.invokeLater(() -> values.set(new ProtocolDialog(null, quiet, checker).ask()));
            DialogFixture protocol = WindowFinder.findDialog("protocol").withTimeout(60, TimeUnit.SECONDS)
                    .using(robot);
            protocol.button("protocol.ok").requireEnabled(DIALOG);
            protocol.textBox("protocol.quiet.holdMs").requireText("1500");
            assertThat(protocol.textBox("protocol.quiet.holdMs").target().getToolTipText())
                    .contains("How long it keeps quiet", "[100, 60000]", "default 1500");
            assertThat(GuiActionRunner.execute(() -> protocol.target().getTitle())).endsWith("protocol quiet");
            assertThat(protocol.robot().finder().findAll(protocol.target(),
                    c -> c instanceof javax.swing.JLabel l && "ms   (1500)".equals(l.getText()))).isNotEmpty();
            // the medium's keys beside the plug-in's own, the thesis' keys not
            protocol.textBox("protocol.collision.checkPeriodMs").requireText("100");
            assertThat(protocol.robot().finder().findAll(protocol.target(), c -> "protocol.beacon.periodMs"
                    .equals(c.getName()))).isEmpty();

            protocol.textBox("protocol.quiet.holdMs").deleteText().enterText("50");
            GuiHarness.awaitText(protocol.label("protocol.message"), "quiet.holdMs: must be [100, 60000], got 50");
            protocol.button("protocol.ok").requireDisabled();
            // set, not typed: a keystroke lost under a loaded Xvfb left a bad value and the dialog open (CI rehearsal)
            protocol.textBox("protocol.quiet.holdMs").setText("2500");
            GuiHarness.awaitText(protocol.label("protocol.message"), " "); // checked and accepted
            GuiHarness.closeWith(protocol, "protocol.ok");
            GuiHarness.await("the protocol dialog's answer", Duration.ofSeconds(20), () -> values.get() != null);

            SettingsCheck.ProtocolChoice chosen = quiet.with(values.get().orElseThrow().values());
            RunSpec spec = r.checked().spec(chosen, Path.of("config"), Files.createDirectories(temp.resolve("run")));
            assertThat(spec.protocol().name()).isEqualTo("quiet");
            assertThat(spec.protocol().parameters()).containsEntry("quiet.holdMs", "2500");
            assertThat(spec.medium().collisionCheckPeriod()).isEqualTo(Duration.ofMillis(100));
        }
    }

    /** Opens the configuration dialog (modal) off the test thread; its answer lands in the reference. */
    private static AtomicReference<Optional<ConfigDialog.Result>> open(DesktopSettings initial, SettingsCheck checker) {
        AtomicReference<Optional<ConfigDialog.Result>> answer = new AtomicReference<>();
        DesktopSettings s = initial.withProtocol(Map.of("collision.checkPeriodMs", "100"));
        SwingUtilities.invokeLater(() -> answer.set(new ConfigDialog(null, s, checker).ask()));
        return answer;
    }

    private static void awaitContents(DialogFixture config, String... items) throws InterruptedException {
        awaitContents(config.comboBox("drones").target(), items);
    }

    private static void awaitContents(javax.swing.JComboBox<?> box, String... items) throws InterruptedException {
        GuiHarness.await("the drop-down to offer " + String.join(", ", items), Duration.ofSeconds(20),
                () -> GuiActionRunner.execute(() -> {
                    if (box.getItemCount() != items.length) {
                        return false;
                    }
                    for (int i = 0; i < items.length; i++) {
                        if (!items[i].equals(box.getItemAt(i))) {
                            return false;
                        }
                    }
                    return true;
                }));
    }

}
