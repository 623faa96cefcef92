package org.collisionsim.vehicle.vagrant;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;
import java.util.stream.Stream;
import org.collisionsim.api.InputException;

/**
 * A folder of drone VMs: sub-folders named 1..N (SPEC §6; at most 253, the host addresses of 192.168.56.0/24
 * left once the host has .1 and broadcast .255), each holding a Vagrantfile. Other sub-folders are ignored.
 */
final class VmFleet {

    static final int MAX_VMS = 253;

    private VmFleet() {
    }

    /** The VM folders, drone 1's first; a gap, a number out of range or a folder without Vagrantfile is bad input. */
    static List<Path> scan(Path dir) throws InputException {
        if (!Files.isDirectory(dir)) {
            throw new InputException(dir, "--vm-dir: not a folder");
        }
        TreeSet<Integer> numbers = new TreeSet<>();
        try (Stream<Path> s = Files.list(dir)) {
            for (Path p : s.filter(Files::isDirectory).toList()) {
                String name = p.getFileName().toString();
                if (!name.matches("[0-9]+")) {
                    continue;
                }
                if (!name.matches("[1-9][0-9]*") || Integer.parseInt(name) > MAX_VMS) {
                    throw new InputException(p, "drone VM folders are numbered 1.." + MAX_VMS);
                }
                numbers.add(Integer.parseInt(name));
            }
        } catch (IOException e) {
            throw new InputException(dir, "--vm-dir: cannot list: " + e.getMessage());
        }
        if (numbers.isEmpty()) {
            throw new InputException(dir, "--vm-dir: holds no drone VM folder (1, 2, ...; vagrant/make-fleet makes them)");
        }
        List<Path> folders = new ArrayList<>();
        for (int n = 1; n <= numbers.last(); n++) {
            Path folder = dir.resolve(Integer.toString(n));
            if (!numbers.contains(n)) {
                throw new InputException(folder, "missing: drone VM folders must be numbered 1.." + numbers.last()
                        + " without gaps");
            }
            if (!Files.isRegularFile(folder.resolve("Vagrantfile"))) {
                throw new InputException(folder, "not a usable Vagrant environment: no Vagrantfile");
            }
            folders.add(folder);
        }
        return folders;
    }

    /** The folders of drones 1..drones; a fleet with fewer VMs than the scenario flies is bad input. */
    static List<Path> forDrones(Path dir, int drones) throws InputException {
        List<Path> fleet = scan(dir);
        if (drones > fleet.size()) {
            throw new InputException(dir, "--vm-dir: holds " + fleet.size() + " drone VM(s) (folders 1.."
                    + fleet.size() + "), the scenario flies " + drones);
        }
        return fleet.subList(0, drones);
    }
}
