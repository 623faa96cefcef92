package org.collisionsim.vehicle.vagrant;

import java.io.IOException;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.security.GeneralSecurityException;
import java.security.KeyPair;
import java.security.KeyPairGenerator;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.apache.sshd.common.config.keys.KeyUtils;
import org.apache.sshd.common.config.keys.PublicKeyEntry;
import org.apache.sshd.common.config.keys.writer.openssh.OpenSSHKeyPairResourceWriter;
import org.apache.sshd.common.keyprovider.KeyPairProvider;
import org.apache.sshd.server.Environment;
import org.apache.sshd.server.ExitCallback;
import org.apache.sshd.server.SshServer;
import org.apache.sshd.server.channel.ChannelSession;
import org.apache.sshd.server.command.Command;
import org.apache.sshd.server.command.CommandFactory;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.vehicle.emulator.EmulatorHost;
import org.collisionsim.vehicle.emulator.EmulatorOptions;

/**
 * What stands in for the drone VMs in the tests: a real SSH server (Apache MINA SSHD, public-key login, its own
 * host key) whose commands start what {@code sim_vehicle.py} would start in the VM, the built-in emulator
 * sending MAVLink by UDP to the command's {@code --out}; and a scripted {@code vagrant} executable answering
 * status, up, halt and ssh-config in Vagrant 2.3's formats, with the delays and failures a test sets per folder.
 */
final class FakeVm implements AutoCloseable {

    /**
     * What the VM command does: FLY starts the built-in emulator; EXIT_EARLY fails at once; SITL runs the command
     * for real, {@code sim_vehicle.py} being vagrant/collisionsim-drone (real arducopter and MAVProxy), as in a VM
     * made from vagrant/.
     */
    enum Behaviour { FLY, EXIT_EARLY, SITL }

    final Path root;
    final Path vagrant;
    final Path identity;
    final KeyPair clientKey;
    final KeyPair hostKey;
    /** The command lines the server was asked to run. */
    final List<String> commands = new CopyOnWriteArrayList<>();
    volatile Behaviour behaviour = Behaviour.FLY;
    /** The key the server accepts; another key is refused. */
    volatile KeyPair acceptedKey;
    private final SshServer server = SshServer.setUpDefaultServer();
    private final List<EmulatorHost> emulators = new CopyOnWriteArrayList<>();

    FakeVm(Path root) throws IOException, GeneralSecurityException {
        this.root = root;
        clientKey = rsa();
        acceptedKey = clientKey;
        hostKey = rsa();
        identity = root.resolve("private_key");
        try (OutputStream out = Files.newOutputStream(identity)) {
            new OpenSSHKeyPairResourceWriter().writePrivateKey(clientKey, "vagrant", null, out);
        }
        Files.setPosixFilePermissions(identity, PosixFilePermissions.fromString("rw-------"));
        vagrant = writeVagrant(root.resolve("bin"));
        server.setHost("127.0.0.1");
        server.setPort(0);
        server.setKeyPairProvider(KeyPairProvider.wrap(hostKey));
        server.setPublickeyAuthenticator((user, key, session) -> user.equals("vagrant")
                && KeyUtils.compareKeys(key, acceptedKey.getPublic()));
        server.setCommandFactory((CommandFactory) (channel, command) -> new VmProcess(command));
        server.start();
    }

    static KeyPair rsa() throws GeneralSecurityException {
        KeyPairGenerator g = KeyPairGenerator.getInstance("RSA");
        g.initialize(2048);
        return g.generateKeyPair();
    }

    int sshPort() {
        return server.getPort();
    }

    /** The known-hosts line another key would have left for this server (a VM rebuilt since). */
    String knownHostsLineWith(KeyPair otherHostKey) {
        return "[127.0.0.1]:" + sshPort() + " " + PublicKeyEntry.toString(otherHostKey.getPublic()) + "\n";
    }

    /**
     * A VM folder n of the fleet: a Vagrantfile (only looked for) and the script's settings, e.g.
     * {@code UP_DELAY_S=30}, {@code HALT_FAIL=1}, {@code UNKNOWN=1}; {@code state} is the machine's state.
     */
    Path folder(int n, String state, String... settings) throws IOException {
        Path f = root.resolve("fleet").resolve(Integer.toString(n));
        Files.createDirectories(f);
        Files.writeString(f.resolve("Vagrantfile"), "# a drone VM (the scripted vagrant does not read it)\n");
        Files.writeString(f.resolve("state"), state + "\n");
        Files.writeString(f.resolve("fake.conf"), "SSH_PORT=" + sshPort() + "\nSSH_KEY='" + identity + "'\n"
                + String.join("\n", settings) + "\n");
        return f;
    }

    Path fleet() {
        return root.resolve("fleet");
    }

    /** What the scripted vagrant was asked in folder n, one command per line. */
    List<String> calls(int n) throws IOException {
        Path log = fleet().resolve(Integer.toString(n)).resolve("calls.log");
        return Files.exists(log) ? Files.readAllLines(log) : List.of();
    }

    String state(int n) throws IOException {
        return Files.readString(fleet().resolve(Integer.toString(n)).resolve("state")).strip();
    }

    private static Path writeVagrant(Path bin) throws IOException {
        Files.createDirectories(bin);
        Path script = bin.resolve("vagrant");
        String text = """
                #!/bin/bash
                # Answers like Vagrant 2.3.4 with the libvirt provider, for the VM folder it runs in.
                . ./fake.conf
                ts=$(date +%s)
                echo "$*" >> calls.log
                fail() { echo "$ts,,ui,error,$2"; echo "$ts,,error-exit,$1,$2"; exit 1; }
                if [ -n "$UNKNOWN" ]; then
                  fail Vagrant::Errors::NoEnvironmentError 'A Vagrant environment or target machine is required to run this\\ncommand. Run `vagrant init` to create a new Vagrant environment. Or%!(VAGRANT_COMMA)\\nget an ID of a target machine from `vagrant global-status` to run\\nthis command on. A final option is to change to a directory with a\\nVagrantfile and to try again.'
                fi
                state=$(cat state)
                case "$1" in
                  status)
                    echo "$ts,default,metadata,provider,libvirt"
                    echo "$ts,default,provider-name,libvirt"
                    echo "$ts,default,state,$state"
                    echo "$ts,default,state-human-short,$state"
                    echo "$ts,default,state-human-long,The Libvirt domain is $state."
                    echo "$ts,,ui,info,Current machine states:\\n\\ndefault                   $state (libvirt)\\n"
                    ;;
                  up)
                    echo "$ts,default,metadata,provider,libvirt"
                    echo "$ts,,ui,info,Bringing machine 'default' up with 'libvirt' provider..."
                    echo "$ts,default,ui,info,==> default: Starting domain."
                    sleep "${UP_DELAY_S:-0}"
                    if [ -n "$UP_FAIL" ]; then
                      fail VagrantPlugins::ProviderLibvirt::Errors::FogCreateServerError 'Error while creating domain: internal error: process exited while connecting to monitor.'
                    fi
                    echo running > state
                    echo "$ts,default,ui,info,==> default: Machine booted and ready!"
                    ;;
                  halt)
                    echo "$ts,default,metadata,provider,libvirt"
                    echo "$ts,default,ui,info,==> default: Attempting graceful shutdown of VM..."
                    if [ -n "$HALT_FAIL" ]; then
                      fail VagrantPlugins::ProviderLibvirt::Errors::FogError 'There was an error talking to Libvirt. The error message is shown\\nbelow:\\n\\nCall to virDomainShutdown failed: Connection reset by peer'
                    fi
                    echo shutoff > state
                    ;;
                  ssh-config)
                    if [ "$state" != running ]; then
                      echo "The provider for this Vagrant-managed machine is reporting that it" >&2
                      echo "is not yet ready for SSH." >&2
                      exit 1
                    fi
                    printf 'Host default\\n  HostName 127.0.0.1\\n  User vagrant\\n  Port %s\\n' "$SSH_PORT"
                    printf '  UserKnownHostsFile /dev/null\\n  StrictHostKeyChecking no\\n  PasswordAuthentication no\\n'
                    printf '  IdentityFile %s\\n  IdentitiesOnly yes\\n  LogLevel FATAL\\n' "$SSH_KEY"
                    printf '  PubkeyAcceptedKeyTypes +ssh-rsa\\n  HostKeyAlgorithms +ssh-rsa\\n\\n'
                    ;;
                  *) fail Vagrant::Errors::CLIInvalidUsage "unknown command $1" ;;
                esac
                """;
        Files.writeString(script, text);
        Files.setPosixFilePermissions(script, PosixFilePermissions.fromString("rwx------"));
        return script;
    }

    @Override
    public void close() throws IOException {
        server.stop(true);
        emulators.forEach(EmulatorHost::close);
    }

    /** One command in the "VM": sim_vehicle.py's options read, the emulator started, alive until the channel closes. */
    private final class VmProcess implements Command {
        private final String command;
        private OutputStream out;
        private ExitCallback exit;
        private EmulatorHost emulator;
        private Process process;

        VmProcess(String command) {
            this.command = command;
        }

        @Override
        public void setInputStream(java.io.InputStream in) {
        }

        @Override
        public void setOutputStream(OutputStream out) {
            this.out = out;
        }

        @Override
        public void setErrorStream(OutputStream err) {
        }

        @Override
        public void setExitCallback(ExitCallback callback) {
            this.exit = callback;
        }

        @Override
        public void start(ChannelSession channel, Environment env) throws IOException {
            commands.add(command);
            if (behaviour == Behaviour.EXIT_EARLY) {
                say("sim_vehicle.py: command not found");
                exit.onExit(127);
                return;
            }
            List<String> args = CommandFactory.split(command);
            if (behaviour == Behaviour.SITL) {
                startProcess(Integer.parseInt(value(args, "--sysid")));
                return;
            }
            String[] home = value(args, "-l").split(",");
            String[] out = value(args, "--out").split(":");
            int sysid = Integer.parseInt(value(args, "--sysid"));
            double speedup = Double.parseDouble(value(args, "--speedup"));
            emulator = new EmulatorHost(speedup, EmulatorOptions.arduCopter357().withSystemId(sysid),
                    w -> { });
            emulators.add(emulator);
            emulator.addUdp(new GeoPoint(Double.parseDouble(home[0]), Double.parseDouble(home[1]),
                    Double.parseDouble(home[2])), Double.parseDouble(home[3]),
                    new InetSocketAddress(out[0], Integer.parseInt(out[1])));
            say("emulated ArduCopter, system id " + sysid + ", MAVLink to " + value(args, "--out"));
        }

        private void say(String line) throws IOException {
            out.write((line + "\r\n").getBytes(StandardCharsets.UTF_8));
            out.flush();
        }

        private String value(List<String> args, String option) throws IOException {
            int i = args.indexOf(option);
            if (i < 0 || i + 1 >= args.size()) {
                throw new IOException("no " + option + " in " + command);
            }
            return args.get(i + 1);
        }

        /** The command in bash, as sshd would run it, with the VM's programs first on the PATH. */
        private void startProcess(int sysid) throws IOException {
            Path vmBin = root.resolve("vm-bin");
            Path opt = root.resolve("vm-opt");
            if (!Files.exists(vmBin)) {
                Files.createDirectories(vmBin);
                Files.createDirectories(opt);
                Files.copy(Path.of("vagrant", "collisionsim-drone"), vmBin.resolve("sim_vehicle.py"),
                        java.nio.file.StandardCopyOption.COPY_ATTRIBUTES);
                Files.copy(Path.of(System.getenv("ARDUCOPTER_BIN")), opt.resolve("arducopter"),
                        java.nio.file.StandardCopyOption.COPY_ATTRIBUTES);
                Files.copy(Path.of("config", "sitl-defaults.param"), opt.resolve("sitl-defaults.param"));
            }
            ProcessBuilder pb = new ProcessBuilder("bash", "-c", command).redirectErrorStream(true);
            pb.environment().put("PATH", vmBin + java.io.File.pathSeparator + System.getenv("PATH"));
            pb.environment().put("COLLISIONSIM_OPT", opt.toString());
            // one SITL per VM would be instance 0; here they share the host, on ports no other test uses
            pb.environment().put("COLLISIONSIM_SITL_INSTANCE", Integer.toString(200 + sysid));
            process = pb.start();
            Thread pump = new Thread(() -> {
                try (var in = process.getInputStream()) {
                    byte[] buf = new byte[4096];
                    for (int n; (n = in.read(buf)) >= 0; ) {
                        out.write(buf, 0, n);
                        out.flush(); // the channel's stream sends only when flushed
                    }
                } catch (IOException e) {
                    // the channel closed first
                }
                try {
                    exit.onExit(process.waitFor());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }, "vm-process-" + sysid);
            pump.setDaemon(true);
            pump.start();
        }

        @Override
        public void destroy(ChannelSession channel) {
            if (emulator != null) {
                emulator.close();
            }
            if (process != null) {
                org.collisionsim.vehicle.sitl.ProcessTree.stop(process, java.time.Duration.ofSeconds(3));
            }
        }
    }
}
