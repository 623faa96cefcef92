package org.collisionsim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.JLabel;
import javax.swing.SwingUtilities;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.finder.WindowFinder;
import org.assertj.swing.fixture.DialogFixture;
import org.collisionsim.cli.PluginJars;
import org.collisionsim.experiment.PluginSources;
import org.collisionsim.experiment.ProtocolCatalog;
import org.collisionsim.experiment.RunSpec;
import org.junit.jupiter.api.BeforeAll;
import org.collisionsim.link.SharedChannel;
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

    private static final String THREE = "missions/multi/3-head-on-and-crossing";
    private static final String TWO = "missions/thesis/2-head-on";

    /** A plug-in of a researcher's own: one parameter, no radio. */
    private static final String QUIET = """
            package lab;

            import java.nio.file.Path;
            import java.util.List;
            import java.util.Map;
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

    /**
     * A plug-in whose values take as long to check as the test wants: its loader waits until the file its one
     * parameter names exists (a check that reads files on a busy machine, made slow on purpose).
     */
    private static final String GATE = """
            package lab;

            import java.nio.file.Files;
            import java.nio.file.Path;
            import java.util.List;
            import java.util.Map;
            import org.collisionsim.api.*;

            public final class Gate implements ProtocolFactory {
                static final List<Parameter> PARAMETERS = List.of(new Parameter("gate.file", "gate",
                        Parameter.Type.TEXT, "", "none", 0, 0, "Checked once this file exists (none: at once)"));

                public String name() { return "gate"; }
                public String description() { return "Checks its values when told"; }
                public List<Parameter> parameters() { return PARAMETERS; }

                public Protocol configure(Path file) throws InputException {
                    ParameterValues v = Parameters.load(file, PARAMETERS);
                    String gate = v.text("gate.file");
                    long deadline = System.nanoTime() + 120_000_000_000L;
                    while (!gate.equals("none") && !Files.exists(Path.of(gate))) {
                        if (System.nanoTime() > deadline) {
                            throw new InputException("gate.file: " + gate + " never appeared");
                        }
                        try {
                            Thread.sleep(10);
                        } catch (InterruptedException e) {
                            Thread.currentThread().interrupt();
                            throw new InputException("gate.file: interrupted");
                        }
                    }
                    if (gate.endsWith(".bad")) {
                        throw new InputException("gate.file: " + gate + " is a bad one");
                    }
                    return new Protocol() {
                        public String name() { return "gate"; }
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
            GuiHarness.awaitChecked(config);
            config.comboBox("drones").requireSelection("3");
            assertThat(config.comboBox("drones").contents()).containsExactly("1", "2", "3");

            GuiHarness.choose(config.comboBox("drones"), "1");
            GuiHarness.fill(config.textBox("speedup"), "12");
            GuiHarness.awaitChecked(config);
            config.comboBox("drones").requireSelection("1"); // another value of the same scenario keeps it

            GuiHarness.fill(config.textBox("scenarioFolder"), TWO);
            awaitContents(config, "1", "2");
            GuiHarness.awaitChecked(config);
            config.comboBox("drones").requireSelection("2");

            GuiHarness.fill(config.textBox("scenarioFolder"), THREE);
            awaitContents(config, "1", "2", "3");
            GuiHarness.awaitChecked(config);
            config.comboBox("drones").requireSelection("3");
            ConfigDialog dialog = (ConfigDialog) config.target();
            assertThat(GuiActionRunner.execute(() -> dialog.checkedNow().drones())).isEqualTo(3);
            assertThat(GuiActionRunner.execute(() -> dialog.settings().drones())).isEqualTo("3");
            GuiHarness.closeWith(config, "cancel");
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
            GuiHarness.awaitChecked(config);
            config.textBox("vmFolder").requireDisabled();

            GuiHarness.setSelected(config.radioButton("backend.vagrant"), true);
            config.textBox("vmFolder").requireEnabled();
            GuiHarness.awaitText(config.label("message"), "--backend vagrant: give the folder of drone VMs with --vm-dir DIR");
            config.button("ok").requireDisabled();
            GuiHarness.fill(config.textBox("vmFolder"), temp.resolve("missing").toString());
            GuiHarness.awaitText(config.label("message"), temp.resolve("missing") + ": --vm-dir: not a folder");
            GuiHarness.fill(config.textBox("vmFolder"), file.toString());
            GuiHarness.awaitText(config.label("message"), file + ": --vm-dir: not a folder");
            config.button("ok").requireDisabled();
            GuiHarness.fill(config.textBox("vmFolder"), fleet.toString());
            GuiHarness.awaitChecked(config);

            GuiHarness.fill(config.textBox("host"), "localhost");
            GuiHarness.awaitText(config.label("message"), "--host-ip: expected an IP address, got 'localhost'");
            config.button("ok").requireDisabled();
            GuiHarness.fill(config.textBox("host"), "127.0.0.1");
            GuiHarness.fill(config.textBox("port"), "70000");
            GuiHarness.awaitText(config.label("message"), "--port: must be 0..65535, got 70000");
            GuiHarness.fill(config.textBox("port"), "14550");
            GuiHarness.awaitChecked(config);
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
    void aSharedChannelCanBeChosenAndReachesTheRun() throws Exception {
        try (GuiHarness h = new GuiHarness(temp)) {
            Robot robot = h.robot(); // first, as in the other tests: it installs the look the dialog is made in
            AtomicReference<Optional<ConfigDialog.Result>> answer = open(DesktopSettings.defaults(),
                    new SettingsCheck(Map.of()));
            DialogFixture config = WindowFinder.findDialog("config").withTimeout(60, TimeUnit.SECONDS)
                    .using(robot);
            GuiHarness.awaitChecked(config);
            assertThat(config.comboBox("link").contents()).containsExactly("unrestricted", "fixed", "80211a", "csma",
                    "csma:logdistance", "ns3");
            GuiHarness.choose(config.comboBox("link"), "csma:logdistance");
            config.textBox("fixedRangeM").requireDisabled();
            GuiHarness.awaitChecked(config);
            GuiHarness.closeWith(config, "ok");

            GuiHarness.await("the dialog's answer", Duration.ofSeconds(20), () -> answer.get() != null);
            ConfigDialog.Result r = answer.get().orElseThrow();
            assertThat(r.settings().linkOption()).isEqualTo("csma:logdistance");
            RunSpec spec = r.checked().spec(r.checked().protocol(), Path.of("config"),
                    Files.createDirectories(temp.resolve("run")));
            assertThat(spec.link()).isInstanceOf(SharedChannel.class);
            assertThat(spec.link().spec()).isEqualTo("csma:logdistance");
        }
    }

    @Test
    void anyPluginTheEngineFindsCanBeChosenWithItsOwnParameters() throws Exception {
        try (GuiHarness h = new GuiHarness(temp)) {
            Robot robot = h.robot();
            Path protocols = Files.createDirectories(temp.resolve("protocols"));
            Path jar = PluginJars.build(temp.resolve("build"), "lab", "Quiet", QUIET);
            Files.move(jar, protocols.resolve("quiet.jar"));
            SettingsCheck checker = new SettingsCheck(Map.of(), ProtocolCatalog.load(
                    new PluginSources(protocols, List.of())));
            AtomicReference<Optional<ConfigDialog.Result>> answer = open(DesktopSettings.defaults(), checker);
            DialogFixture config = WindowFinder.findDialog("config").withTimeout(60, TimeUnit.SECONDS).using(robot);
            GuiHarness.awaitChecked(config);
            // what `collisionsim protocols` lists, the jar's included; "none" is the protocol switched off
            awaitContents(config.comboBox("protocolName").target(), "dtn", "epidemic", "mbcap", "quiet", "spray-and-wait",
                    "thesis");
            config.comboBox("protocolName").requireSelection("thesis");
            GuiHarness.choose(config.comboBox("protocolName"), "quiet");
            GuiHarness.awaitChecked(config);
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
            GuiHarness.awaitChecked(protocol);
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

            GuiHarness.fill(protocol.textBox("protocol.quiet.holdMs"), "50");
            GuiHarness.awaitText(protocol.label("protocol.message"), "quiet.holdMs: must be [100, 60000], got 50");
            protocol.button("protocol.ok").requireDisabled();
            GuiHarness.fill(protocol.textBox("protocol.quiet.holdMs"), "2500");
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

    /**
     * On a busy machine a check takes seconds: OK pressed before it is back is kept and closes the dialog once the
     * values pass; if they fail, the press is dropped and the message says why.
     */
    @Test
    void anOkPressedWhileTheValuesAreStillBeingCheckedTakesEffectWhenTheyPass() throws Exception {
        try (GuiHarness h = new GuiHarness(temp)) {
            Robot robot = h.robot();
            Path protocols = Files.createDirectories(temp.resolve("protocols"));
            Files.move(PluginJars.build(temp.resolve("build"), "lab", "Gate", GATE), protocols.resolve("gate.jar"));
            SettingsCheck checker = new SettingsCheck(Map.of(), ProtocolCatalog.load(
                    new PluginSources(protocols, List.of())));
            SettingsCheck.ProtocolChoice gate = SettingsCheck.choice(checker.catalog(), "gate", Map.of());
            Path bad = temp.resolve("gate.bad");
            Path good = temp.resolve("gate.good");

            AtomicReference<Optional<ProtocolDialog.Result>> values = new AtomicReference<>();
            SwingUtilities.invokeLater(() -> values.set(new ProtocolDialog(null, gate, checker).ask()));
            DialogFixture protocol = WindowFinder.findDialog("protocol").withTimeout(60, TimeUnit.SECONDS)
                    .using(robot);
            GuiHarness.awaitChecked(protocol); // no file named ("none"): checked at once

            // the check now waits for the file
            GuiHarness.fill(protocol.textBox("protocol.gate.file"), bad.toString());
            pressUntilPending(protocol);
            Files.writeString(bad, "x");
            GuiHarness.awaitText(protocol.label("protocol.message"), "gate.file: " + bad + " is a bad one");
            protocol.button("protocol.ok").requireDisabled();
            assertThat(protocol.target().isShowing()).isTrue();

            GuiHarness.fill(protocol.textBox("protocol.gate.file"), good.toString());
            protocol.button("protocol.ok").requireEnabled();
            pressUntilPending(protocol);
            assertThat(values.get()).isNull();
            Files.writeString(good, "x");
            GuiHarness.await("the protocol dialog's answer", Duration.ofSeconds(60), () -> values.get() != null);
            assertThat(values.get().orElseThrow().values()).containsEntry("gate.file", good.toString());
        }
    }

    /** Presses OK until the dialog says it will close once its values pass. */
    private static void pressUntilPending(DialogFixture protocol) throws InterruptedException {
        JLabel message = protocol.label("protocol.message").target();
        GuiHarness.clickUntil(protocol.button("protocol.ok"), "OK to be kept until the check is back",
                () -> "checking… (OK as soon as the values pass)".equals(message.getText()));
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
