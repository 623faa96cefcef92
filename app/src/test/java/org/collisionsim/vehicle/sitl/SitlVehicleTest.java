package org.collisionsim.vehicle.sitl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.LockSupport;
import java.util.function.BooleanSupplier;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.vehicle.MavEndpoint;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** SitlVehicle against stand-in scripts: real processes, no SITL needed. */
class SitlVehicleTest {

    private static final GeoPoint HOME = new GeoPoint(39.48, -0.35, 12.5);
    private static final Duration DEADLINE = Duration.ofSeconds(10);

    @TempDir
    Path binDir;
    @TempDir
    Path workRoot;

    @Test
    void startsTheBinaryWithItsArgumentsInItsOwnFolderAndLogs() throws Exception {
        Path binary = FakeSitl.write(binDir, FakeSitl.Behaviour.LISTEN);
        try (SitlBackend backend = FakeSitl.backend(binary, workRoot, DEADLINE)) {
            assertThat(backend.name()).isEqualTo("sitl");
            SitlVehicle vehicle = backend.create(3, HOME, -90, null);
            vehicle.start();
            Path dir = workRoot.resolve("sitl-3");
            List<String> args = Files.readAllLines(dir.resolve("args.txt"));
            String instance = args.get(2);
            assertThat(args).containsExactly("-S", "-I", instance, "--home", "39.48,-0.35,12.5,270", "--model", "+",
                    "--disable-fgview", "--speedup", "10", "--defaults", dir.resolve("defaults.parm").toString(), "-w");
            assertThat(Path.of(Files.readString(dir.resolve("cwd.txt")).strip())).isEqualTo(dir);
            assertThat(Files.readString(dir.resolve("defaults.parm"))).contains("FRAME_CLASS 1")
                    .endsWith("SYSID_THISMAV 3\n");

            int port = 5760 + 10 * Integer.parseInt(instance);
            assertThat(vehicle.endpoint()).isEqualTo(new MavEndpoint.Tcp(new InetSocketAddress("127.0.0.1", port)));
            try (Socket socket = new Socket()) {
                socket.connect(vehicle.endpoint().address(), 2000);
            }
            Path log = workRoot.resolve("sitl-3.log");
            awaitTrue(() -> read(log).contains("fake sitl on stderr"));
            assertThat(read(log)).contains("fake sitl on stdout");

            ProcessHandle sitl = vehicle.processHandle();
            ProcessHandle child = child(dir);
            vehicle.close();
            assertThat(ProcessTree.ended(sitl)).isTrue();
            assertThat(ProcessTree.ended(child)).isTrue();
            assertThat(vehicle.died()).isNotDone();
            vehicle.close();
        }
    }

    @Test
    void diedCompletesWhenTheProcessExitsOnItsOwn() throws Exception {
        Path binary = FakeSitl.write(binDir, FakeSitl.Behaviour.EXIT_ON_REQUEST);
        try (SitlBackend backend = FakeSitl.backend(binary, workRoot, DEADLINE);
                SitlVehicle vehicle = backend.create(1, HOME, 0, null)) {
            vehicle.start();
            assertThat(vehicle.died()).isNotDone();
            Files.createFile(workRoot.resolve("sitl-1/exit-now"));
            assertThat(vehicle.died().get(DEADLINE.toSeconds(), TimeUnit.SECONDS))
                    .contains("drone 1").contains("code 3").contains("sitl-1.log");
        }
    }

    @Test
    void closeKillsAProcessTreeThatIgnoresSigterm() throws Exception {
        Path binary = FakeSitl.write(binDir, FakeSitl.Behaviour.IGNORE_TERM);
        try (SitlBackend backend = FakeSitl.backend(binary, workRoot, DEADLINE)) {
            SitlVehicle vehicle = backend.create(2, HOME, 0, null);
            vehicle.start();
            ProcessHandle sitl = vehicle.processHandle();
            ProcessHandle child = child(workRoot.resolve("sitl-2"));
            vehicle.close();
            assertThat(ProcessTree.ended(sitl)).isTrue();
            assertThat(ProcessTree.ended(child)).isTrue();
            assertThat(vehicle.died()).isNotDone();
        }
    }

    @Test
    void backendCloseEndsVehiclesTheirOwnerLeftOpen() throws Exception {
        Path binary = FakeSitl.write(binDir, FakeSitl.Behaviour.LISTEN);
        SitlVehicle one;
        SitlVehicle two;
        try (SitlBackend backend = FakeSitl.backend(binary, workRoot, DEADLINE)) {
            one = backend.create(1, HOME, 0, null);
            two = backend.create(2, HOME, 0, null);
            one.start();
            two.start();
            assertThat(one.endpoint().address().getPort()).isNotEqualTo(two.endpoint().address().getPort());
            ProcessHandle first = one.processHandle();
            ProcessHandle second = two.processHandle();
            backend.close();
            assertThat(ProcessTree.ended(first)).isTrue();
            assertThat(ProcessTree.ended(second)).isTrue();
        }
    }

    @Test
    void startFailsWhenTheProcessExitsBeforeListening() throws Exception {
        Path binary = FakeSitl.write(binDir, FakeSitl.Behaviour.EXIT_AT_ONCE);
        try (SitlBackend backend = FakeSitl.backend(binary, workRoot, DEADLINE);
                SitlVehicle vehicle = backend.create(4, HOME, 0, null)) {
            assertThatThrownBy(vehicle::start).isInstanceOf(IOException.class)
                    .hasMessageContaining("drone 4").hasMessageContaining("code 7");
            assertThatThrownBy(vehicle::endpoint).isInstanceOf(IllegalStateException.class);
        }
    }

    @Test
    void startGivesUpAndEndsTheProcessWhenItNeverListens() throws Exception {
        Path binary = FakeSitl.write(binDir, FakeSitl.Behaviour.SILENT);
        try (SitlBackend backend = FakeSitl.backend(binary, workRoot, Duration.ofSeconds(1));
                SitlVehicle vehicle = backend.create(5, HOME, 0, null)) {
            assertThatThrownBy(vehicle::start).isInstanceOf(IOException.class).hasMessageContaining("did not listen");
            assertThat(ProcessTree.ended(vehicle.processHandle())).isTrue();
            assertThat(childAlive(workRoot.resolve("sitl-5"))).isFalse();
        }
    }

    @Test
    void droneIdsAreLimitedToEightBitSystemIds() throws Exception {
        Path binary = FakeSitl.write(binDir, FakeSitl.Behaviour.LISTEN);
        try (SitlBackend backend = FakeSitl.backend(binary, workRoot, DEADLINE)) {
            assertThatThrownBy(() -> backend.create(256, HOME, 0, null)).isInstanceOf(IllegalArgumentException.class)
                    .hasMessageContaining("255");
            assertThatThrownBy(() -> backend.create(0, HOME, 0, null)).isInstanceOf(IllegalArgumentException.class);
        }
    }

    private static ProcessHandle child(Path dir) throws IOException {
        long pid = Long.parseLong(Files.readString(dir.resolve("child.pid")).strip());
        Optional<ProcessHandle> handle = ProcessHandle.of(pid);
        assertThat(handle).as("child %d running", pid).isPresent();
        return handle.get();
    }

    private static boolean childAlive(Path dir) throws IOException {
        long pid = Long.parseLong(Files.readString(dir.resolve("child.pid")).strip());
        return ProcessHandle.of(pid).map(h -> !ProcessTree.ended(h)).orElse(false);
    }

    private static String read(Path file) {
        try {
            return Files.exists(file) ? Files.readString(file) : "";
        } catch (IOException e) {
            return "";
        }
    }

    private static void awaitTrue(BooleanSupplier condition) throws InterruptedException {
        long deadline = System.nanoTime() + DEADLINE.toNanos();
        while (!condition.getAsBoolean()) {
            assertThat(System.nanoTime()).as("condition within %s", DEADLINE).isLessThan(deadline);
            LockSupport.parkNanos(Duration.ofMillis(20).toNanos());
        }
    }
}
