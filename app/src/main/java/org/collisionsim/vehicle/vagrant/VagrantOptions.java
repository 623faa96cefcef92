package org.collisionsim.vehicle.vagrant;

import java.nio.file.Files;
import java.nio.file.Path;
import org.collisionsim.api.InputException;

/**
 * How the vagrant backend finds and drives the drone VMs.
 *
 * @param vmDir      the fleet: sub-folders 1..N, each a Vagrant environment (drone n flies in folder n)
 * @param vagrant    the vagrant executable: a name looked up on the PATH or a path
 * @param vmCommand  what runs in the VM over SSH, a {@link VmCommand} template
 * @param knownHosts the SSH known-hosts file the VMs' host keys are checked against and first recorded in
 * @param timeouts   of every step
 */
public record VagrantOptions(Path vmDir, String vagrant, String vmCommand, Path knownHosts,
                             VagrantTimeouts timeouts) {

    /**
     * The fleet's folder must be given and be a folder (the command line's --vm-dir and the desktop's field):
     * said before the results folder is made; the fleet's own checks come when the VMs are looked at.
     */
    public static void checkVmDir(Path vmDir) throws InputException {
        if (vmDir == null) {
            throw new InputException("--backend vagrant: give the folder of drone VMs with --vm-dir DIR");
        }
        if (!Files.isDirectory(vmDir)) {
            throw new InputException(vmDir, "--vm-dir: not a folder");
        }
    }

    /** The fleet holds VMs 1..drones (a battery says so before its first run boots them). */
    public void checkFleetFor(int drones) throws InputException {
        VmFleet.forDrones(vmDir, drones);
    }

    /** The known-hosts file when none is named: the fleet's own, so a key is trusted across runs. */
    public static Path defaultKnownHosts(Path vmDir) {
        return vmDir.resolve("known_hosts");
    }
}
