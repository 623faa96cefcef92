package org.collisionsim.vehicle.vagrant;

import java.time.Duration;

/**
 * How long each step of a drone VM's start and stop may take (wall time). Defaults fit a VM under QEMU without
 * hardware acceleration, where {@code vagrant up} takes 3 to 4 minutes.
 *
 * @param status    {@code vagrant status}
 * @param up        {@code vagrant up}
 * @param halt      {@code vagrant halt}
 * @param sshConfig {@code vagrant ssh-config}
 * @param ssh       connecting, authenticating and opening the command's channel, each
 */
public record VagrantTimeouts(Duration status, Duration up, Duration halt, Duration sshConfig, Duration ssh) {

    public static VagrantTimeouts defaults() {
        return new VagrantTimeouts(Duration.ofSeconds(60), Duration.ofMinutes(15), Duration.ofMinutes(3),
                Duration.ofSeconds(60), Duration.ofSeconds(30));
    }

    public VagrantTimeouts withUp(Duration d) {
        return new VagrantTimeouts(status, d, halt, sshConfig, ssh);
    }
}
