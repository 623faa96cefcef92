package org.collisionsim.vehicle.sitl;

import java.io.IOException;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * Hands out SITL instance numbers ({@code -I n}) whose ports are free. SITL n listens on TCP 5760+10n (MAVLink),
 * 5762+10n and 5763+10n (more serial ports) and UDP 5501+10n (RC input), all on every interface. A port
 * check alone races with another run starting at the same moment, so each instance is also reserved by a
 * lock file that every CollisionSimulator on this machine honours.
 */
final class SitlInstances {

    /** SITL keeps the instance in 8 bits: 256 would reuse instance 0's ports (SPEC section 5). */
    static final int MAX_INSTANCE = 255;
    private static final int MAVLINK_BASE_PORT = 5760;
    private static final int[] TCP_OFFSETS = {0, 2, 3};
    private static final int RC_IN_BASE_PORT = 5501;

    /** Says whether nothing else uses an instance's ports. */
    interface PortProbe {
        boolean free(int instance);
    }

    /** An instance held until closed. */
    static final class Reservation implements AutoCloseable {
        private final int instance;
        private final FileChannel channel;
        private final FileLock lock;

        private Reservation(int instance, FileChannel channel, FileLock lock) {
            this.instance = instance;
            this.channel = channel;
            this.lock = lock;
        }

        int instance() {
            return instance;
        }

        @Override
        public void close() {
            try {
                lock.release();
                channel.close();
            } catch (IOException e) {
                // The lock dies with the channel or, at worst, with this JVM.
            }
        }
    }

    private final Path lockDir;
    private final PortProbe probe;

    SitlInstances(Path lockDir, PortProbe probe) {
        this.lockDir = lockDir;
        this.probe = probe;
    }

    /** Reservations in the system temporary folder, ports checked by binding them. */
    static SitlInstances machineWide() {
        return new SitlInstances(Path.of(System.getProperty("java.io.tmpdir"), "collisionsim-sitl"),
                SitlInstances::portsFree);
    }

    static int mavlinkPort(int instance) {
        return MAVLINK_BASE_PORT + 10 * instance;
    }

    /** The lowest instance that is neither reserved nor using ports. */
    Reservation reserve() throws IOException {
        Files.createDirectories(lockDir);
        for (int instance = 0; instance <= MAX_INSTANCE; instance++) {
            Reservation reservation = tryLock(instance);
            if (reservation == null) {
                continue;
            }
            if (probe.free(instance)) {
                return reservation;
            }
            reservation.close();
        }
        throw new IOException("no free SITL instance: ports " + mavlinkPort(0) + ".." + mavlinkPort(MAX_INSTANCE)
                + " (step 10) are all in use or reserved in " + lockDir);
    }

    private Reservation tryLock(int instance) throws IOException {
        FileChannel channel = FileChannel.open(lockDir.resolve("instance-" + instance + ".lock"),
                StandardOpenOption.CREATE, StandardOpenOption.WRITE);
        try {
            FileLock lock = channel.tryLock();
            if (lock != null) {
                return new Reservation(instance, channel, lock);
            }
        } catch (OverlappingFileLockException e) {
            // Held by another backend in this JVM.
        }
        channel.close();
        return null;
    }

    /** True if this process can bind every port SITL instance n would bind. */
    static boolean portsFree(int instance) {
        int step = 10 * instance;
        for (int offset : TCP_OFFSETS) {
            try (ServerSocket socket = new ServerSocket()) {
                socket.bind(new InetSocketAddress(MAVLINK_BASE_PORT + offset + step));
            } catch (IOException e) {
                return false;
            }
        }
        try (DatagramSocket socket = new DatagramSocket(new InetSocketAddress(RC_IN_BASE_PORT + step))) {
            return true;
        } catch (IOException e) {
            return false;
        }
    }
}
