package org.collisionsim.vehicle.emulator;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The emulated firmware is an independent model of ArduCopter: it must not use the controller's MAVLink
 * conversions or constants (org.collisionsim.mavlink), or a mistake there would be mirrored instead of caught. Only
 * the composition hands out the product's DroneState. The drivers around the model (socket host, virtual-time
 * backend, vehicles, the port that frames the bytes) carry frames with the product's codec and are not the model.
 */
class EmulatorIndependenceTest {

    private static final Path PACKAGE = Path.of("app/src/main/java/org/collisionsim/vehicle/emulator");
    private static final Set<String> DRIVERS = Set.of("EmulatorHost.java", "EmulatedVehicle.java",
            "EmulatedBackend.java", "HostedCopter.java", "CopterPort.java", "VirtualEmulatedBackend.java",
            "EmulatedCopterVehicle.java");
    private static final Map<String, Set<String>> ALLOWED = Map.of("EmulatedCopter.java",
            Set.of("import org.collisionsim.mavlink.DroneState;", "import org.collisionsim.mavlink.CopterMode;"));

    @Test
    void theModelUsesNothingOfTheControllersMavlinkPackage() throws IOException {
        Map<String, List<String>> found = new TreeMap<>();
        try (Stream<Path> files = Files.list(PACKAGE)) {
            for (Path f : files.filter(p -> p.toString().endsWith(".java")).toList()) {
                String name = f.getFileName().toString();
                if (DRIVERS.contains(name)) {
                    continue;
                }
                List<String> uses = Files.readAllLines(f).stream().map(String::strip)
                        .filter(l -> l.contains("org.collisionsim.mavlink"))
                        .filter(l -> !ALLOWED.getOrDefault(name, Set.of()).contains(l)).toList();
                if (!uses.isEmpty()) {
                    found.put(name, uses);
                }
            }
        }
        assertThat(found).isEmpty();
    }
}
