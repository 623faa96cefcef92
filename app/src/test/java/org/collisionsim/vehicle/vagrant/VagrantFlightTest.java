package org.collisionsim.vehicle.vagrant;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.collisionsim.avoidance.MediumConfig;
import org.collisionsim.cli.Main;
import org.collisionsim.experiment.Experiment;
import org.collisionsim.experiment.ExperimentConfig;
import org.collisionsim.experiment.ProtocolCatalog;
import org.collisionsim.experiment.ExperimentListener;
import org.collisionsim.experiment.RunSpec;
import org.collisionsim.experiment.Runner;
import org.collisionsim.experiment.VehicleOptions;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.link.LinkModels;
import org.collisionsim.api.InputException;
import org.collisionsim.mission.Scenario;
import org.collisionsim.mission.ScenarioLoader;
import org.collisionsim.report.DroneResult;
import org.collisionsim.report.RunResult;
import org.collisionsim.vehicle.Vehicle;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.parallel.ResourceLock;

/**
 * The vagrant backend end to end, with a scripted vagrant and a real SSH server standing in for the VMs: status,
 * halt, up, ssh-config, SSH login with the key Vagrant names, the VM command, MAVLink by UDP, a flight, halt; and
 * each way it can fail, with its one line.
 */
class VagrantFlightTest {

    private static final Path SCENARIO = Path.of("missions", "thesis", "1-perpendicular");
    /** As the other flight tests: fast, yet safe from the simulated-time timeouts on a loaded machine. */
    private static final double SPEEDUP = 15;
    private static final VagrantTimeouts SHORT = new VagrantTimeouts(Duration.ofSeconds(20), Duration.ofSeconds(20),
            Duration.ofSeconds(20), Duration.ofSeconds(20), Duration.ofSeconds(10));

    @TempDir
    Path tmp;
    private FakeVm vm;

    @BeforeEach
    void startVms() throws Exception {
        vm = new FakeVm(tmp);
    }

    @AfterEach
    void stopVms() throws Exception {
        vm.close();
    }

    private RunSpec spec(VagrantTimeouts timeouts) throws Exception {
        Scenario scenario = new ScenarioLoader().load(SCENARIO, 5, null);
        Path protocol = tmp.resolve("protocol.properties");
        Files.writeString(protocol, "collision.checkPeriodMs = 500\n");
        VagrantOptions vms = new VagrantOptions(vm.fleet(), vm.vagrant.toString(), VmCommand.DEFAULT_TEMPLATE,
                VagrantOptions.defaultKnownHosts(vm.fleet()), timeouts);
        return new RunSpec(scenario, VagrantBackend.NAME, ExperimentConfig.defaults(2, SPEEDUP, 5, 1), null,
                Path.of("config"), tmp.resolve("out"), ProtocolCatalog.builtIn().find("none").configure(null), MediumConfig.defaults(),
                LinkModels.parse("unrestricted"), Experiment.CollisionPolicy.RECORD)
                .withVehicles(new VehicleOptions(new InetSocketAddress("127.0.0.1", 0), vms, null));
    }

    @Test
    @ResourceLock("collisionsim-emulated-flights")
    void fliesTheFirstScenarioInTwoVmsAndHaltsThem() throws Exception {
        vm.folder(1, "shutoff");
        vm.folder(2, "running"); // left running by an earlier run: halted before it is booted again

        RunResult result = new Runner().run(spec(SHORT), ExperimentListener.SILENT);

        assertThat(result.outcome()).as("abort reason: %s", result.abortReason()).isEqualTo("completed");
        for (DroneResult d : result.drones()) {
            assertThat(d.landed()).as("drone %d landed", d.id()).isTrue();
            assertThat(d.waypointsReached()).as("drone %d waypoints", d.id()).isPositive();
        }
        assertThat(vm.calls(1)).containsExactly("status --machine-readable", "up --machine-readable",
                "status --machine-readable", "ssh-config", "halt --machine-readable");
        assertThat(vm.calls(2)).containsExactly("status --machine-readable", "halt --machine-readable",
                "up --machine-readable", "status --machine-readable", "ssh-config", "halt --machine-readable");
        // times read from the vehicles' own clocks, as on SITL: a VM may lag far behind the speed-up
        assertThat(result.configuration().get("vehicleClockRateDuringTest")).matches("1:[0-9.]+,2:[0-9.]+");
        assertThat(vm.state(1)).isEqualTo("shutoff");
        assertThat(vm.state(2)).isEqualTo("shutoff");
        assertThat(vm.commands).hasSize(2).allSatisfy(c -> assertThat(c).startsWith("sim_vehicle.py -v ArduCopter -l ")
                .contains(" --out 127.0.0.1:").contains(" --speedup 15"));
        assertThat(vm.commands).anySatisfy(c -> assertThat(c).contains("--sysid 1"))
                .anySatisfy(c -> assertThat(c).contains("--sysid 2"));
        // first contact recorded: one line for the one server both "VMs" share
        assertThat(Files.readAllLines(vm.fleet().resolve("known_hosts")))
                .singleElement().asString().startsWith("[127.0.0.1]:" + vm.sshPort() + " ssh-rsa ");
        assertThat(tmp.resolve("out/vm-1.log")).content().contains("emulated ArduCopter, system id 1");
        assertThat(tmp.resolve("out/vagrant-2.log")).content().contains("==> default: Machine booted and ready!");
    }

    @Test
    void aVagrantUpThatTakesTooLongAbortsTheRunNamingTheFolder() throws Exception {
        vm.folder(1, "shutoff");
        vm.folder(2, "shutoff", "UP_DELAY_S=60");

        RunResult result = new Runner().run(spec(SHORT.withUp(Duration.ofSeconds(1))), ExperimentListener.SILENT);

        assertThat(result.outcome()).isEqualTo("aborted");
        assertThat(result.abortReason()).isEqualTo("drone 2 did not start: " + vm.fleet().resolve("2")
                + ": vagrant up failed: did not finish within 1 s (see " + tmp.resolve("out/vagrant-2.log") + ")");
        assertThat(vm.calls(2)).last().isEqualTo("halt --machine-readable");
    }

    @Test
    void aFolderVagrantDoesNotKnowIsBadInputOfOneLineBeforeAnyVmBoots() throws Exception {
        vm.folder(1, "shutoff");
        vm.folder(2, "shutoff", "UNKNOWN=1");
        StringWriter err = new StringWriter();

        int exit = Main.execute(new PrintWriter(new StringWriter()), new PrintWriter(err, true), "run",
                SCENARIO.toString(), "--backend", "vagrant", "--vm-dir", vm.fleet().toString(), "--vagrant-bin",
                vm.vagrant.toString(), "--out", tmp.resolve("out").toString());

        assertThat(exit).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(err.toString().lines()).containsExactly("collisionsim: " + vm.fleet().resolve("2")
                + ": not a usable Vagrant environment: vagrant status failed: A Vagrant environment or target machine"
                + " is required to run this command. (Vagrant::Errors::NoEnvironmentError)");
        assertThat(vm.calls(1)).containsExactly("status --machine-readable");
    }

    @Test
    void aRefusedKeyAbortsTheRun() throws Exception {
        vm.folder(1, "shutoff");
        vm.folder(2, "shutoff");
        vm.acceptedKey = FakeVm.rsa();

        RunResult result = new Runner().run(spec(SHORT), ExperimentListener.SILENT);

        assertThat(result.outcome()).isEqualTo("aborted");
        assertThat(result.abortReason()).startsWith("drone 1 did not start: VM " + vm.fleet().resolve("1")
                + ": SSH authentication of vagrant@127.0.0.1:" + vm.sshPort() + " with the key " + vm.identity
                + " refused").doesNotContain("\n");
        assertThat(vm.commands).isEmpty();
    }

    @Test
    void aChangedHostKeyIsRefused() throws Exception {
        vm.folder(1, "shutoff");
        vm.folder(2, "shutoff");
        Files.writeString(vm.fleet().resolve("known_hosts"), vm.knownHostsLineWith(FakeVm.rsa()));

        RunResult result = new Runner().run(spec(SHORT), ExperimentListener.SILENT);

        assertThat(result.outcome()).isEqualTo("aborted");
        assertThat(result.abortReason()).startsWith("drone 1 did not start: VM " + vm.fleet().resolve("1")
                + ": the host key of ").contains(" changed (").contains("refused").doesNotContain("\n");
        assertThat(vm.commands).isEmpty();
    }

    @Test
    void aCommandThatEndsIsADeadDrone() throws Exception {
        vm.folder(1, "shutoff");
        vm.folder(2, "shutoff");
        vm.behaviour = FakeVm.Behaviour.EXIT_EARLY;

        RunResult result = new Runner().run(spec(SHORT), ExperimentListener.SILENT);

        assertThat(result.outcome()).isEqualTo("aborted");
        assertThat(result.abortReason()).contains("the command in VM ").contains(" ended with exit status 127; see ")
                .doesNotContain("\n");
        assertThat(tmp.resolve("out/vm-1.log")).content().contains("sim_vehicle.py: command not found");
    }

    @Test
    void aHaltThatFailsAtShutdownIsWarnedAboutNamingTheFolder() throws Exception {
        vm.folder(1, "shutoff", "HALT_FAIL=1");
        ByteArrayOutputStream console = new ByteArrayOutputStream();
        VagrantOptions vms = new VagrantOptions(vm.fleet(), vm.vagrant.toString(), VmCommand.DEFAULT_TEMPLATE,
                tmp.resolve("known_hosts"), SHORT);
        VagrantBackend backend = new VagrantBackend(vms, 1, tmp.resolve("out"), 1,
                new PrintStream(console, true, StandardCharsets.UTF_8));
        Vehicle v = backend.create(1, new GeoPoint(39.48, -0.35, 0), 0, new InetSocketAddress("127.0.0.1", 9));
        v.start();
        v.close();

        backend.close();

        String failure = vm.fleet().resolve("1") + ": vagrant halt failed: There was an error talking to Libvirt."
                + " (VagrantPlugins::ProviderLibvirt::Errors::FogError)";
        assertThat(backend.haltFailures()).containsExactly(failure);
        assertThat(console.toString(StandardCharsets.UTF_8)).contains("warning: " + failure + "\n")
                .contains("warning: 1 VM(s) may still be running");
        assertThat(v.died()).isNotDone(); // closed by its owner: no death
    }

    @Test
    void tooFewVmsForTheScenarioIsBadInput() throws Exception {
        vm.folder(1, "shutoff");

        assertThatThrownBy(() -> new Runner().run(spec(SHORT), ExperimentListener.SILENT))
                .isInstanceOf(InputException.class)
                .hasMessage(vm.fleet() + ": --vm-dir: holds 1 drone VM(s) (folders 1..1), the scenario flies 2");
        assertThat(vm.calls(1)).isEmpty();
    }

    /** A battery on the fleet: each run boots the VMs, flies, halts them; one run at a time. */
    @Test
    @ResourceLock("collisionsim-emulated-flights")
    void aBatteryFliesEachRunInTheVmsOneAtATime() throws Exception {
        vm.folder(1, "shutoff");
        vm.folder(2, "shutoff");
        Path dir = tmp.resolve("scenarios");
        Path scenario = Files.createDirectories(dir.resolve(SCENARIO.getFileName()));
        for (String f : new String[] {"mission.kml", "speeds.txt"}) {
            Files.copy(SCENARIO.resolve(f), scenario.resolve(f));
        }
        Path out = tmp.resolve("battery");
        StringWriter err = new StringWriter();

        int exit = Main.execute(new PrintWriter(new StringWriter()), new PrintWriter(err, true), "battery",
                dir.toString(), "--backend", "vagrant", "--vm-dir", vm.fleet().toString(), "--vagrant-bin",
                vm.vagrant.toString(), "--speedup", "15", "--out", out.toString());

        assertThat(exit).as(err.toString()).isZero();
        assertThat(Files.readAllLines(out.resolve("battery.log"))).hasSize(2)
                .allSatisfy(line -> assertThat(line).contains("completed"));
        assertThat(out.resolve("plan.json")).content().contains("\"vmDir\" : \"" + vm.fleet().toAbsolutePath());
        for (int id = 1; id <= 2; id++) {
            // booted and halted once per run, never two runs at once
            assertThat(vm.calls(id)).containsExactly("status --machine-readable", "up --machine-readable",
                    "status --machine-readable", "ssh-config", "halt --machine-readable",
                    "status --machine-readable", "up --machine-readable", "status --machine-readable", "ssh-config",
                    "halt --machine-readable");
        }
        assertThat(out.resolve("1-perpendicular/with-avoidance/vm-2.log")).content()
                .contains("emulated ArduCopter, system id 2");
        assertThat(vm.commands).hasSize(4);
    }

    @Test
    void aBatteryOnVmsRefusesWhatTheFleetCannotDoBeforeWritingAnything() throws Exception {
        vm.folder(1, "shutoff");
        Path out = tmp.resolve("battery");
        String[] base = {"battery", "missions/thesis", "--backend", "vagrant", "--vm-dir", vm.fleet().toString(),
                "--vagrant-bin", vm.vagrant.toString(), "--out", out.toString()};
        assertThat(refusal(base)).isEqualTo("collisionsim: " + vm.fleet()
                + ": --vm-dir: holds 1 drone VM(s) (folders 1..1), the scenario flies 2");
        assertThat(refusal(concat(base, "--jobs", "2")))
                .isEqualTo("collisionsim: --jobs: a fleet of VMs flies one run at a time (--backend vagrant), got 2");
        assertThat(refusal(concat(base, "--executor", "slurm"))).isEqualTo("collisionsim: --executor slurm: the "
                + "drone VMs are this machine's; fly a vagrant battery with the local executor");
        assertThat(out).doesNotExist();
        assertThat(vm.calls(1)).isEmpty();
    }

    private static String[] concat(String[] a, String... b) {
        String[] all = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, all, a.length, b.length);
        return all;
    }

    private static String refusal(String... args) {
        StringWriter err = new StringWriter();
        int exit = Main.execute(new PrintWriter(new StringWriter()), new PrintWriter(err, true), args);
        assertThat(exit).isEqualTo(Main.EXIT_BAD_INPUT);
        return err.toString().strip();
    }
}
