package org.collisionsim.vehicle.vagrant;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Reading what Vagrant prints (outputs of Vagrant 2.3.4 here), the fleet folder and the VM command template. */
class VagrantOutputTest {

    @TempDir
    Path dir;

    @Test
    void readsTheMachineStateAndVagrantsErrorAsOneLine() {
        MachineReadable status = MachineReadable.parse("""
                1797401416,default,metadata,provider,libvirt
                1797401416,default,provider-name,libvirt
                1797401416,default,state,not_created
                1797401416,default,state-human-short,not created
                1797401416,,ui,info,Current machine states:\\n\\ndefault                   not created (libvirt)
                """);
        assertThat(status.machineValue("state")).contains("not_created");
        assertThat(status.errorExit()).isEmpty();

        // printed by vagrant 2.3.4 in a folder with a Vagrantfile and no provider installed
        MachineReadable failed = MachineReadable.parse("1797401416,,ui,error,No usable default provider could be"
                + " found for your system.\\n\\nVagrant relies on interactions with 3rd party systems%!(VAGRANT_COMMA)"
                + " known as\\n\"providers\"\n1797401416,,error-exit,Vagrant::Errors::NoDefaultProvider,No usable"
                + " default provider could be found for your system.\\n\\nVagrant relies on interactions with 3rd"
                + " party systems%!(VAGRANT_COMMA) known as\\n\"providers\"\n");
        assertThat(failed.errorExit()).contains("No usable default provider could be found for your system."
                + " (Vagrant::Errors::NoDefaultProvider)");
        assertThat(failed.machineValue("state")).isEmpty();
    }

    @Test
    void readsTheFirstHostOfAnSshConfigWithAQuotedIdentityFile() {
        String config = """
                Host default
                  HostName 192.168.121.57
                  User vagrant
                  Port 22
                  UserKnownHostsFile /dev/null
                  StrictHostKeyChecking no
                  IdentityFile "/home/a researcher/fleet/1/.vagrant/machines/default/libvirt/private_key"
                  IdentitiesOnly yes

                Host other
                  HostName 10.0.0.9
                """;
        assertThat(SshTarget.parse(config)).contains(new SshTarget("192.168.121.57", 22, "vagrant",
                Path.of("/home/a researcher/fleet/1/.vagrant/machines/default/libvirt/private_key")));
        assertThat(SshTarget.parse("Host default\n  HostName 127.0.0.1\n  User vagrant\n")).isEmpty();
        assertThat(SshTarget.parse("Host default\n  HostName h\n  User u\n  Port x\n  IdentityFile k\n")).isEmpty();
    }

    @Test
    void aFleetIsFolders1ToNEachWithAVagrantfile() throws Exception {
        for (String n : new String[] {"1", "2", "box"}) {
            Files.createDirectories(dir.resolve(n));
        }
        Files.writeString(dir.resolve("1/Vagrantfile"), "");
        Files.writeString(dir.resolve("2/Vagrantfile"), "");
        assertThat(VmFleet.scan(dir)).containsExactly(dir.resolve("1"), dir.resolve("2"));

        Files.createDirectories(dir.resolve("4"));
        assertThatThrownBy(() -> VmFleet.scan(dir)).isInstanceOf(InputException.class)
                .hasMessage(dir.resolve("3") + ": missing: drone VM folders must be numbered 1..4 without gaps");
        Files.createDirectories(dir.resolve("3"));
        Files.writeString(dir.resolve("3/Vagrantfile"), "");
        assertThatThrownBy(() -> VmFleet.scan(dir)).isInstanceOf(InputException.class)
                .hasMessage(dir.resolve("4") + ": not a usable Vagrant environment: no Vagrantfile");
        Files.createDirectories(dir.resolve("254"));
        assertThatThrownBy(() -> VmFleet.scan(dir)).hasMessage(dir.resolve("254")
                + ": drone VM folders are numbered 1..253");
        assertThatThrownBy(() -> VmFleet.scan(dir.resolve("nowhere"))).hasMessageEndingWith("--vm-dir: not a folder");
    }

    @Test
    void theVmCommandTemplateIsCheckedAndFilledIn() throws Exception {
        assertThat(VmCommand.parse(VmCommand.DEFAULT_TEMPLATE).expand(3, new GeoPoint(39.48, -0.35, 12.5), -90,
                new InetSocketAddress("192.168.56.1", 14550), 0.1))
                .isEqualTo("sim_vehicle.py -v ArduCopter -l 39.48,-0.35,12.5,270 --out 192.168.56.1:14550"
                        + " --sysid 3 --speedup 0.1");
        assertThatThrownBy(() -> VmCommand.parse("run {lat} {sysid}")).isInstanceOf(InputException.class)
                .hasMessage("--vm-command: unknown placeholder {sysid} (known: {id} {lat} {lon} {alt} {heading}"
                        + " {host} {port} {speedup})");
        assertThatThrownBy(() -> VmCommand.parse(" ")).hasMessage("--vm-command: empty");
    }
}
