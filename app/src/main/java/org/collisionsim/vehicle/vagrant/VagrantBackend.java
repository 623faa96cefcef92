package org.collisionsim.vehicle.vagrant;

import java.io.IOException;
import java.io.PrintStream;
import java.net.InetSocketAddress;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.collisionsim.api.GeoPoint;
import org.collisionsim.api.InputException;
import org.collisionsim.vehicle.Executables;
import org.collisionsim.vehicle.Vehicle;
import org.collisionsim.vehicle.VehicleBackend;

/**
 * Drones in Vagrant VMs, as the thesis ran them (SPEC §6): drone n flies in the VM of folder n of the fleet.
 * Each VM has its own worker (the thesis' VM thread) that, from construction on, runs {@code vagrant status},
 * {@code vagrant halt} if the VM is running, {@code vagrant up} and {@code vagrant ssh-config}; the vehicle then
 * logs in and starts the VM command. At {@link #close()} (and on Ctrl-C) every VM is halted, in parallel, and
 * each failure reported.
 */
public final class VagrantBackend implements VehicleBackend {

    public static final String NAME = "vagrant";

    /** What the vehicles share. */
    record Shared(List<Path> folders, VmCommand command, VmShell shell, VagrantTimeouts timeouts, Path outDir,
                  double speedup) {
        Path folder(int droneId) {
            return folders.get(droneId - 1);
        }
    }

    private final VagrantOptions options;
    private final Shared shared;
    private final PrintStream console;
    private final List<VagrantCli> vms = new ArrayList<>();
    private final List<CompletableFuture<SshTarget>> booted = new ArrayList<>();
    private final ExecutorService workers;
    private final Set<VagrantVehicle> open = ConcurrentHashMap.newKeySet();
    private final List<String> haltFailures = new CopyOnWriteArrayList<>();
    private final Thread shutdownHook = new Thread(this::haltAll, "vagrant-shutdown");
    private boolean closed;
    private boolean halted;

    /**
     * Checks the fleet and every VM's state at once (a folder Vagrant does not take is bad input, before any VM
     * boots), then boots the first {@code drones} VMs in the background.
     *
     * @param console where progress and warnings go (the user waits minutes for a VM)
     * @throws InputException a folder that is not a usable Vagrant environment, too few VMs, a bad VM command
     */
    public VagrantBackend(VagrantOptions options, int drones, Path outDir, double speedup, PrintStream console)
            throws InputException {
        this.options = options;
        this.console = console;
        List<Path> used = VmFleet.forDrones(options.vmDir(), drones);
        VmCommand command = VmCommand.parse(options.vmCommand());
        String vagrant = Executables.find(options.vagrant(), "--vagrant-bin", System.getenv("PATH"),
                "install Vagrant 2.3 or later, see vagrant/README.md").toString();
        for (int id = 1; id <= drones; id++) {
            vms.add(new VagrantCli(vagrant, used.get(id - 1), outDir.resolve("vagrant-" + id + ".log")));
        }
        AtomicInteger n = new AtomicInteger();
        workers = Executors.newFixedThreadPool(drones, r -> {
            Thread t = new Thread(r, "vm-" + n.incrementAndGet());
            t.setDaemon(true);
            return t;
        });
        List<String> states;
        try {
            states = statuses();
        } catch (InputException e) {
            workers.shutdownNow();
            throw e;
        }
        shared = new Shared(List.copyOf(used), command, new VmShell(options.knownHosts()), options.timeouts(), outDir,
                speedup);
        Runtime.getRuntime().addShutdownHook(shutdownHook);
        for (int i = 0; i < drones; i++) {
            VagrantCli vm = vms.get(i);
            String state = states.get(i);
            booted.add(CompletableFuture.supplyAsync(() -> boot(vm, state), workers));
        }
    }

    /** Every VM's state, asked in parallel; a null state is a failure the VM's worker reports when it starts. */
    private List<String> statuses() throws InputException {
        List<Future<String>> asked = vms.stream().map(vm -> workers.submit(() -> {
            try {
                return vm.status(options.timeouts().status());
            } catch (VagrantException e) {
                if (e.getMessage().contains("did not finish")) {
                    return null; // slow, not bad input: the worker tries again and reports it
                }
                throw e;
            }
        })).toList();
        List<String> states = new ArrayList<>();
        for (int i = 0; i < asked.size(); i++) {
            try {
                states.add(asked.get(i).get());
            } catch (ExecutionException e) {
                throw new InputException(vms.get(i).folder(), "not a usable Vagrant environment: "
                        + e.getCause().getMessage().replace(vms.get(i).folder() + ": ", ""));
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new InputException("interrupted while asking Vagrant for the VMs' states");
            }
        }
        return states;
    }

    private SshTarget boot(VagrantCli vm, String knownState) {
        try {
            long t0 = System.nanoTime();
            String state = knownState != null ? knownState : vm.status(options.timeouts().status());
            if (state.equals("running")) {
                // A VM left running (an earlier run that crashed) would still run an old SITL.
                console.println(vm.folder() + ": running; vagrant halt first");
                vm.halt(options.timeouts().halt());
            }
            console.println(vm.folder() + ": vagrant up (was " + state + ")");
            vm.up(options.timeouts().up());
            String after = vm.status(options.timeouts().status());
            if (!after.equals("running")) {
                throw new VagrantException(vm.folder(), "vagrant up", "the machine is " + after + " afterwards");
            }
            SshTarget target = vm.sshConfig(options.timeouts().sshConfig());
            console.printf("%s: up in %.0f s, SSH %s%n", vm.folder(), (System.nanoTime() - t0) / 1e9, target);
            return target;
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    @Override
    public String name() {
        return NAME;
    }

    /** SITL in a VM runs at whatever speed the guest allows (under TCG far below the speed-up), on its own clock. */
    @Override
    public boolean ownClock() {
        return true;
    }

    /** The vehicle of VM folder {@code droneId}; drone ids are 1..the number of VMs booted. */
    @Override
    public Vehicle create(int droneId, GeoPoint home, double headingDeg, InetSocketAddress controllerUdp) {
        if (droneId < 1 || droneId > booted.size()) {
            throw new IllegalArgumentException("drone " + droneId + ": only " + booted.size() + " VMs were booted");
        }
        VagrantVehicle v = new VagrantVehicle(droneId, home, headingDeg, controllerUdp, booted.get(droneId - 1),
                shared, open::remove);
        open.add(v);
        return v;
    }

    /** The halt failures of {@link #close()}, one line each (also printed as warnings). */
    public List<String> haltFailures() {
        return List.copyOf(haltFailures);
    }

    /** Ends the SSH sessions still open, stops booting VMs and halts every VM; the failures are warned about. */
    @Override
    public void close() {
        synchronized (this) {
            if (closed) {
                return;
            }
            closed = true;
        }
        haltAll();
        try {
            Runtime.getRuntime().removeShutdownHook(shutdownHook);
        } catch (IllegalStateException alreadyShuttingDown) {
            // The hook is running or about to: it does the same work.
        }
    }

    private synchronized void haltAll() {
        List.copyOf(open).forEach(VagrantVehicle::close);
        workers.shutdownNow(); // a vagrant up still running is ended with its children
        try {
            workers.awaitTermination(options.timeouts().status().toMillis(), TimeUnit.MILLISECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        if (halted) {
            return; // Ctrl-C after close
        }
        halted = true;
        Map<VagrantCli, String> failures = new ConcurrentHashMap<>();
        // One thread per VM: n slow halts cost one halt's time.
        List<Thread> halts = vms.stream().map(vm -> new Thread(() -> {
            try {
                vm.halt(options.timeouts().halt());
            } catch (IOException e) {
                failures.put(vm, e.getMessage());
            }
        }, "vm-halt")).toList();
        halts.forEach(Thread::start);
        for (Thread t : halts) {
            try {
                t.join();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                break;
            }
        }
        shared.shell().close();
        for (VagrantCli vm : vms) {
            String failure = failures.get(vm);
            if (failure != null) {
                haltFailures.add(failure);
                console.println("warning: " + failure);
            }
        }
        if (!failures.isEmpty()) {
            console.println("warning: " + failures.size() + " VM(s) may still be running: halt them by hand"
                    + " (vagrant halt in their folders)");
        }
    }
}
