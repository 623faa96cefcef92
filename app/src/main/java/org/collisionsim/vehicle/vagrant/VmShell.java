package org.collisionsim.vehicle.vagrant;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.KeyPair;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.apache.sshd.client.SshClient;
import org.apache.sshd.client.channel.ChannelExec;
import org.apache.sshd.client.keyverifier.AcceptAllServerKeyVerifier;
import org.apache.sshd.client.keyverifier.KnownHostsServerKeyVerifier;
import org.apache.sshd.client.session.ClientSession;
import org.apache.sshd.common.config.keys.KeyUtils;
import org.apache.sshd.common.keyprovider.FileKeyPairProvider;
import java.time.Duration;

/**
 * The SSH client of every drone VM (Apache MINA SSHD): public-key login with the identity file Vagrant names,
 * the VM's host key checked against a known-hosts file (a key seen for the first time is recorded, a changed key
 * is refused), then one command on a pseudo-terminal, so that closing the session hangs up the VM's processes.
 */
final class VmShell implements AutoCloseable {

    /** A command running in a VM: its SSH session and channel. */
    record Running(ClientSession session, ChannelExec channel) implements AutoCloseable {
        /** Closes the channel (the VM side gets SIGHUP) and the session, without waiting for the peer. */
        @Override
        public void close() {
            channel.close(true);
            session.close(true);
        }
    }

    private final SshClient client = SshClient.setUpDefaultClient();
    private final Path knownHosts;
    /** Why a session's host key was refused, to tell that apart from other failures of the same session. */
    private final Map<ClientSession, String> refusedKeys = new ConcurrentHashMap<>();

    VmShell(Path knownHosts) {
        this.knownHosts = knownHosts.toAbsolutePath();
        KnownHostsServerKeyVerifier verifier = new KnownHostsServerKeyVerifier(AcceptAllServerKeyVerifier.INSTANCE,
                this.knownHosts);
        verifier.setModifiedServerKeyAcceptor((session, remote, entry, expected, actual) -> {
            refusedKeys.put(session, "the host key of " + remote + " changed (" + KeyUtils.getFingerPrint(actual)
                    + ", recorded " + KeyUtils.getFingerPrint(expected) + " in " + this.knownHosts
                    + "); refused: if the VM was rebuilt, delete its line there");
            return false;
        });
        client.setServerKeyVerifier(verifier);
        client.start();
    }

    /**
     * Logs in and starts the command, its output (stdout and stderr, through the terminal) going to {@code out}.
     *
     * @throws IOException one line: unreachable, host key changed, key unreadable, authentication refused
     */
    Running start(SshTarget target, String command, OutputStream out, Duration timeout) throws IOException {
        KeyPair key = identity(target.identityFile());
        ClientSession session;
        try {
            session = client.connect(target.user(), target.host(), target.port()).verify(timeout).getSession();
        } catch (IOException e) {
            throw new IOException("cannot reach SSH at " + target.host() + ":" + target.port() + ": " + oneLine(e), e);
        }
        try {
            session.addPublicKeyIdentity(key);
            try {
                session.auth().verify(timeout);
            } catch (IOException e) {
                String refused = refusedKeys.get(session);
                throw new IOException(refused != null ? refused : "SSH authentication of " + target
                        + " with the key " + target.identityFile() + " refused: " + oneLine(e), e);
            }
            ChannelExec channel = session.createExecChannel(command);
            channel.setUsePty(true);
            channel.setOut(out);
            channel.setRedirectErrorStream(true);
            try {
                channel.open().verify(timeout);
            } catch (IOException e) {
                throw new IOException("the VM at " + target + " did not start the command: " + oneLine(e), e);
            }
            return new Running(session, channel);
        } catch (IOException | RuntimeException e) {
            session.close(true);
            throw e;
        } finally {
            refusedKeys.remove(session);
        }
    }

    private static KeyPair identity(Path file) throws IOException {
        if (!Files.isReadable(file)) {
            throw new IOException("the SSH key " + file + " (vagrant ssh-config's IdentityFile) cannot be read");
        }
        try {
            for (KeyPair k : new FileKeyPairProvider(file).loadKeys(null)) {
                return k;
            }
        } catch (RuntimeException e) {
            throw new IOException("the SSH key " + file + " cannot be loaded: " + oneLine(e), e);
        }
        throw new IOException("the SSH key " + file + " holds no key");
    }

    private static String oneLine(Exception e) {
        String m = e.getMessage() != null ? e.getMessage() : e.getClass().getSimpleName();
        return m.replaceAll("\\s+", " ").strip();
    }

    @Override
    public void close() {
        try {
            client.stop();
        } catch (RuntimeException e) {
            // stopping: the sessions are gone either way
        }
    }
}
